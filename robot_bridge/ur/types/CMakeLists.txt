# Values of the UR controller shared by the clients and the simulator.
graspd_library(graspd_bridge_ur_types
  SOURCES ur_types.cc
  PUBLIC_DEPS graspd_core_common graspd_bridge_motion)

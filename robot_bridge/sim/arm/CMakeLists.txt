# The simulated UR5 shared by every simulator server.
graspd_library(graspd_sim_ur_arm
  SOURCES simulated_ur_arm.cc
  PUBLIC_DEPS graspd_bridge_ur_types graspd_bridge_motion graspd_core_arms Threads::Threads)

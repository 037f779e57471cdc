# The simulated controller's RTDE server over the shared simulated UR5.
graspd_library(graspd_sim_rtde
  SOURCES rtde_server.cc
  PUBLIC_DEPS graspd_sim_ur_arm graspd_bridge_rtde graspd_bridge_net graspd_core_common
              Threads::Threads)

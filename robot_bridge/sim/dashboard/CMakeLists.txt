# The simulated controller's Dashboard server over the shared simulated UR5.
graspd_library(graspd_sim_dashboard
  SOURCES dashboard_server.cc
  PUBLIC_DEPS graspd_sim_ur_arm graspd_sim_rtde graspd_bridge_net graspd_core_common
              Threads::Threads)

# RTDE client ↔ simulator over loopback.
graspd_test(sim_rtde_server_test
  SOURCES rtde_server_test.cc
  DEPS graspd_sim_rtde graspd_bridge_rtde Threads::Threads)

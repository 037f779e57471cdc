# Dashboard client ↔ simulator over loopback.
graspd_test(sim_dashboard_server_test
  SOURCES dashboard_server_test.cc
  DEPS graspd_sim_dashboard graspd_bridge_dashboard Threads::Threads)

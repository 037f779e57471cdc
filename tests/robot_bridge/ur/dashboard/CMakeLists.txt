graspd_test(bridge_dashboard_client_test
  SOURCES dashboard_client_test.cc
  DEPS graspd_bridge_dashboard Threads::Threads)

# The RTDE client (codec and raw-peer framing cases).
graspd_test(bridge_rtde_protocol_test
  SOURCES rtde_protocol_test.cc rtde_data_test.cc
  DEPS graspd_bridge_rtde)
graspd_test(bridge_rtde_client_test
  SOURCES rtde_client_test.cc
  DEPS graspd_bridge_rtde Threads::Threads)

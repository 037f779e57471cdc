# RTDE client (state, port 30004).
graspd_library(graspd_bridge_rtde
  SOURCES rtde_protocol.cc rtde_data.cc rtde_state_fields.cc rtde_client.cc
  PUBLIC_DEPS graspd_bridge_net graspd_bridge_ur_types graspd_core_common)

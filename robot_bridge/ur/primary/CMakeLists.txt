# Primary/secondary interface client (script upload, robot state).
graspd_library(graspd_bridge_primary
  SOURCES primary_protocol.cc primary_client.cc
  PUBLIC_DEPS graspd_bridge_net graspd_bridge_ur_types graspd_bridge_motion graspd_core_common)

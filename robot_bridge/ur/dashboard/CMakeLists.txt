# Dashboard client (power, brakes, modes, port 29999).
graspd_library(graspd_bridge_dashboard
  SOURCES dashboard_client.cc
  PUBLIC_DEPS graspd_bridge_net graspd_bridge_ur_types graspd_core_common)

# The external-control pattern (reverse, trajectory and script-command ports).
graspd_library(graspd_bridge_external_control
  SOURCES external_control_protocol.cc control_script.cc external_control.cc
  PUBLIC_DEPS graspd_bridge_net graspd_bridge_motion graspd_core_common Threads::Threads)

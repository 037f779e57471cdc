# Tests of the RTDE and Dashboard clients (codec and raw-peer framing cases);
# the client ↔ simulator cases live in tests/robot_bridge/sim/rtde.cmake.
graspd_test(bridge_rtde_protocol_test
  SOURCES rtde_protocol_test.cc rtde_data_test.cc
  DEPS graspd_bridge_rtde)
graspd_test(bridge_rtde_client_test
  SOURCES rtde_client_test.cc
  DEPS graspd_bridge_rtde Threads::Threads)
graspd_test(bridge_dashboard_client_test
  SOURCES dashboard_client_test.cc
  DEPS graspd_bridge_dashboard Threads::Threads)
# UR state → the vendor-neutral ArmState.
if(TARGET graspd_bridge_ur_arm)
  graspd_test(bridge_ur_arm_state_test SOURCES ur_arm_state_test.cc DEPS graspd_bridge_ur_arm)
endif()
# UrArmController against the whole simulated controller.
if(TARGET graspd_bridge_ur_arm AND TARGET graspd_sim_ur_controller)
  graspd_test(bridge_ur_arm_controller_test
    SOURCES ur_arm_controller_test.cc
    DEPS graspd_bridge_ur_arm graspd_sim_ur_controller Threads::Threads)
endif()

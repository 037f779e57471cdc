# RTDE (state, port 30004) and Dashboard (power, brakes, modes, port 29999)
# clients; include()d from robot_bridge/ur/CMakeLists.txt.
graspd_library(graspd_bridge_rtde
  SOURCES rtde_protocol.cc rtde_data.cc rtde_state_fields.cc rtde_client.cc
  PUBLIC_DEPS graspd_bridge_net graspd_bridge_ur_types graspd_core_common)
graspd_library(graspd_bridge_dashboard
  SOURCES dashboard_client.cc
  PUBLIC_DEPS graspd_bridge_net graspd_bridge_ur_types graspd_core_common)
# The ArmController for UR arms: RTDE + Dashboard + primary interface +
# external control (external_control.cmake, included after this fragment;
# target names resolve at generate time).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/external_control.cmake)
  graspd_library(graspd_bridge_ur_arm
    SOURCES ur_arm_controller.cc ur_arm_state.cc
    PUBLIC_DEPS graspd_bridge_rtde graspd_bridge_dashboard graspd_bridge_external_control
                graspd_bridge_primary graspd_bridge_motion graspd_bridge_ur_types graspd_core_common
                Threads::Threads)
endif()

# The ArmController for UR arms: RTDE + Dashboard + primary interface +
# external control, and the UR state as the motion layer's ArmState.
graspd_library(graspd_bridge_ur_arm
  SOURCES ur_arm_controller.cc ur_arm_state.cc
  PUBLIC_DEPS graspd_bridge_rtde graspd_bridge_dashboard graspd_bridge_external_control
              graspd_bridge_primary graspd_bridge_motion graspd_bridge_ur_types graspd_core_common
              Threads::Threads)

# UR state → the vendor-neutral ArmState.
graspd_test(bridge_ur_arm_state_test SOURCES ur_arm_state_test.cc DEPS graspd_bridge_ur_arm)
# UrArmController against the whole simulated controller.
if(TARGET graspd_sim_ur_controller)
  graspd_test(bridge_ur_arm_controller_test
    SOURCES ur_arm_controller_test.cc
    DEPS graspd_bridge_ur_arm graspd_sim_ur_controller Threads::Threads)
endif()

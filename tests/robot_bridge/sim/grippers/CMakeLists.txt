graspd_test(bridge_onrobot_rg_sim_test SOURCES onrobot_rg_sim_test.cc
  DEPS graspd_sim_grippers Threads::Threads)
graspd_test(bridge_robotiq_2f_sim_test SOURCES robotiq_2f_sim_test.cc
  DEPS graspd_sim_grippers Threads::Threads)
graspd_test(bridge_gripper_sim_main_test SOURCES gripper_sim_main_test.cc
  DEPS graspd_bridge_net)
target_compile_definitions(bridge_gripper_sim_main_test PRIVATE
  GRASPD_GRIPPER_SIM_PATH="$<TARGET_FILE:graspd-gripper-sim>")
add_dependencies(bridge_gripper_sim_main_test graspd-gripper-sim)

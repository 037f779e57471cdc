graspd_test(sim_external_control_program_test SOURCES external_control_program_test.cc
  DEPS graspd_sim_ur_controller Threads::Threads)
graspd_test(sim_primary_interface_server_test SOURCES primary_interface_server_test.cc
  DEPS graspd_sim_ur_controller)
graspd_test(sim_ur_controller_test SOURCES ur_controller_sim_test.cc
  DEPS graspd_sim_ur_controller Threads::Threads)
target_compile_definitions(sim_ur_controller_test PRIVATE
  GRASPD_UR_SIM_BINARY="$<TARGET_FILE:graspd-ur-sim>")
add_dependencies(sim_ur_controller_test graspd-ur-sim)

# The whole simulated UR controller: primary/secondary interface server, the
# external-control program, RTDE and Dashboard over the simulated arm, and its
# executable graspd-ur-sim.
graspd_library(graspd_sim_ur_controller
  SOURCES primary_interface_server.cc external_control_program.cc ur_controller_sim.cc
  PUBLIC_DEPS graspd_sim_ur_arm graspd_sim_rtde graspd_sim_dashboard graspd_bridge_primary
              graspd_bridge_external_control graspd_bridge_net graspd_core_common Threads::Threads)
add_executable(graspd-ur-sim ur_sim_main.cc)
target_link_libraries(graspd-ur-sim PRIVATE graspd_sim_ur_controller)
set_target_properties(graspd-ur-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${GRASPD_SIM_RUNTIME_DIR})
graspd_target_warnings(graspd-ur-sim)

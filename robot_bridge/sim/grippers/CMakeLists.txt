# Simulated OnRobot RG (libmodbus server) and Robotiq 2F (URCap socket)
# gripper controllers, and graspd-gripper-sim serving one of them.
pkg_check_modules(MODBUS REQUIRED IMPORTED_TARGET libmodbus)
graspd_library(graspd_sim_grippers
  SOURCES onrobot_rg_sim.cc robotiq_2f_sim.cc
  PUBLIC_DEPS graspd_core_common graspd_bridge_net graspd_bridge_grippers Threads::Threads
  PRIVATE_DEPS PkgConfig::MODBUS)
add_executable(graspd-gripper-sim gripper_sim_main.cc)
target_link_libraries(graspd-gripper-sim PRIVATE graspd_sim_grippers Threads::Threads)
set_target_properties(graspd-gripper-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                    ${GRASPD_SIM_RUNTIME_DIR})
graspd_target_warnings(graspd-gripper-sim)

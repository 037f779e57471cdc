# Gripper drivers on their controllers' own protocols (docs/architecture.md, robot_bridge/): OnRobot
# RG2 / RG6 over Modbus TCP (libmodbus), Robotiq 2F over the URCap socket; and
# the finger model the gripper simulators share.
pkg_check_modules(MODBUS REQUIRED IMPORTED_TARGET libmodbus)
graspd_library(graspd_bridge_grippers
  SOURCES gripper_models.cc gripper_factory.cc onrobot_rg_driver.cc robotiq_2f_driver.cc
          simulated_fingers.cc
  PUBLIC_DEPS graspd_core_common graspd_bridge_net
  PRIVATE_DEPS PkgConfig::MODBUS)

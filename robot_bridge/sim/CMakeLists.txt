# Protocol-faithful controller simulators (loopback by default), one library per folder:
#   arm/         the simulated UR5 shared by every simulator server
#   rtde/        the simulated controller's RTDE server
#   dashboard/   its Dashboard server
#   controller/  primary interface, external-control program, the whole UR controller and
#                its executable graspd-ur-sim
#   grippers/    OnRobot RG (libmodbus server) and Robotiq 2F (URCap socket), graspd-gripper-sim
# The executables are written to this folder of the build tree (scripts/robot_demo.sh).
set(GRASPD_SIM_RUNTIME_DIR ${CMAKE_CURRENT_BINARY_DIR})
foreach(component arm rtde dashboard controller grippers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()

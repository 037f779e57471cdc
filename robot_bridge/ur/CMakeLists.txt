# Universal Robots drivers, one library per folder:
#   types/             robot and safety modes and one state sample (shared with the simulator)
#   rtde/              RTDE client (state, port 30004)
#   dashboard/         Dashboard client (power, brakes, modes, port 29999)
#   primary/           primary/secondary interface client (script upload, robot state)
#   external_control/  the external-control pattern (reverse, trajectory and script-command ports)
#   arm/               the ArmController for UR arms over all of the above
foreach(component types rtde dashboard primary external_control arm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()

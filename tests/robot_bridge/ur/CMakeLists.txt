# Tests of robot_bridge/ur: one folder per library, mirroring the source tree;
# the client ↔ simulator cases live in tests/robot_bridge/sim/.
foreach(component rtde dashboard primary external_control arm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()

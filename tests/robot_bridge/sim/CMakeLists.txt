# Tests of robot_bridge/sim: one folder per library, mirroring the source tree.
foreach(component arm rtde dashboard controller grippers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()

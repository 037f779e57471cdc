# robot_bridge/: controller drivers, protocol-faithful controller simulators and
# the graspd-bridge executable (docs/architecture.md, robot_bridge/). Each folder is one component.
find_package(PkgConfig REQUIRED)
foreach(component net motion ur grippers sim bridge)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()

# The bridge's cell file (robot_bridge/bridge/cell.example.yaml): reading and checking it.
find_package(yaml-cpp REQUIRED)
graspd_library(graspd_bridge_cell
  SOURCES cell_config.cc
  PUBLIC_DEPS graspd_core_common graspd_bridge_motion Eigen3::Eigen
  PRIVATE_DEPS graspd_core_arms yaml-cpp)

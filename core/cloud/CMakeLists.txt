# The point cloud every core algorithm consumes (point_cloud.h).
graspd_library(graspd_core_cloud
  SOURCES point_cloud.cc
  PUBLIC_DEPS Eigen3::Eigen)

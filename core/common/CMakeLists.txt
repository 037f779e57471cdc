graspd_library(graspd_core_common
  SOURCES result.cc ../cloud/point_cloud.cc
  PUBLIC_DEPS Eigen3::Eigen)

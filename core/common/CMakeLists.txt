graspd_library(graspd_core_common
  SOURCES result.cc
  PUBLIC_DEPS Eigen3::Eigen)

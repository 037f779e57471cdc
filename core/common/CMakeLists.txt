graspd_library(graspd_core_common
  SOURCES result.cc local_address.cc secret_file.cc
  PUBLIC_DEPS Eigen3::Eigen)

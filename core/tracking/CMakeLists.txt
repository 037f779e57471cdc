# Closed-loop grasp averaging (pipeline C): Eigen only.
graspd_library(graspd_core_tracking
  SOURCES grasp_tracker.cc
  PUBLIC_DEPS graspd_core_common graspd_core_grasp)

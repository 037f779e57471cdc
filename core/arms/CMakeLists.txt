# Dual-arm choice (pipeline B): Eigen only.
graspd_library(graspd_core_arms
  SOURCES arm_selector.cc
  PUBLIC_DEPS graspd_core_common graspd_core_grasp)

graspd_library(graspd_core_planning
  SOURCES tabletop_planner.cc organized_projection.cc support_footprint.cc
  PUBLIC_DEPS graspd_core_common graspd_core_grasp
  PRIVATE_DEPS graspd_core_segmentation)

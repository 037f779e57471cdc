graspd_library(graspd_core_grasp
  SOURCES gripper.cc box_grasp_rule.cc rank_grasps.cc
  PUBLIC_DEPS graspd_core_common)

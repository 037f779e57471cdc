# Antipodal grasp sampling (pipeline B): local frames over core/mesh's PCA
# normals and kd-tree, hand hypotheses, ranking. No PCL.
graspd_library(graspd_core_antipodal
  SOURCES antipodal_grasp_sampler.cc local_frame.cc hand_evaluator.cc grasp_ranking.cc
  PUBLIC_DEPS graspd_core_cloud graspd_core_common graspd_core_grasp
  PRIVATE_DEPS graspd_core_mesh graspd_core_segmentation)

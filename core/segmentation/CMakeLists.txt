graspd_library(graspd_core_segmentation
  SOURCES workspace_crop.cc voxel_downsampler.cc support_plane_estimator.cc
          euclidean_clusterer.cc oriented_box_fitter.cc convex_hull_2d.cc
  PUBLIC_DEPS graspd_core_cloud graspd_core_common)

# Pipeline D: a phone's images → sparse reconstruction → the object → virtual views → grasps.
graspd_library(graspd_core_pipeline_capture
  SOURCES capture_pipeline.cc
  PUBLIC_DEPS graspd_core_cloud graspd_core_common graspd_core_grasp graspd_core_io graspd_core_generative
              graspd_core_capture_sfm graspd_core_capture
  PRIVATE_DEPS graspd_core_segmentation graspd_core_antipodal)

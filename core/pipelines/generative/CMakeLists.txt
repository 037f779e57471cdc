# Pipeline C: depth (+ colour) → grasp maps → grasps; single frame or tracked over frames.
graspd_library(graspd_core_pipeline_generative
  SOURCES generative_planning.cc grasp_tracking_pipeline.cc
  PUBLIC_DEPS graspd_core_common graspd_core_grasp graspd_core_io graspd_core_detection
              graspd_core_generative graspd_core_tracking)

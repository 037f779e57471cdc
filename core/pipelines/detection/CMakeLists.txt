# Pipeline B: detection → labelled clouds → class-aware segmentation → boxes →
# antipodal grasps, on one frame or registered over views into a model.
graspd_library(graspd_core_pipeline_detection
  SOURCES detection_planner.cc object_in_frame.cc object_model_pipeline.cc
  PUBLIC_DEPS graspd_core_cloud graspd_core_common graspd_core_grasp graspd_core_io graspd_core_detection
              graspd_core_object_segmentation graspd_core_antipodal graspd_core_registration
              graspd_core_segmentation
  PRIVATE_DEPS graspd_core_planning graspd_core_mesh)

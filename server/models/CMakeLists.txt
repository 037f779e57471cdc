# Models loaded at start-up (detector, segmentation table, depth planners).
graspd_library(graspd_server_models
  SOURCES pipeline_models.cc
  PUBLIC_DEPS graspd_core_common graspd_core_detection graspd_core_object_segmentation
              graspd_core_generative graspd_server_config)

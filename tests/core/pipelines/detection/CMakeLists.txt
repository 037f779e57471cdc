# Pipeline B (real detector on the TUM desk frame).
graspd_test(detection_planner_test SOURCES detection_planner_test.cc
  DEPS graspd_core_pipeline_detection graspd_core_io graspd_test_support)
graspd_test(object_model_pipeline_test SOURCES object_model_pipeline_test.cc
  DEPS graspd_core_pipeline_detection graspd_core_io graspd_test_support)

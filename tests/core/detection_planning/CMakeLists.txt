# Tests of core/detection_planning (real detector on the TUM desk frame).
graspd_test(detection_planner_test SOURCES detection_planner_test.cc
  DEPS graspd_core_detection_planning graspd_core_io graspd_test_support)

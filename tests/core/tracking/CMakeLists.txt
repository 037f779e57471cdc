# Tests of core/tracking.
graspd_test(grasp_tracker_test SOURCES grasp_tracker_test.cc DEPS graspd_core_tracking)

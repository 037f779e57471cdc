# Tests of core/detection.
graspd_test(object_detector_test SOURCES object_detector_test.cc DEPS graspd_core_detection)

# Tests of core/detection. The detector tests run the shared Yolo-Fastest
# models on real images; the decoder and file tests use hand-written input.
graspd_test(object_detector_test SOURCES object_detector_test.cc DEPS graspd_core_detection)
graspd_test(yolo_output_decoder_test SOURCES yolo_output_decoder_test.cc
            DEPS graspd_core_detection)
graspd_test(model_files_test SOURCES model_files_test.cc DEPS graspd_core_detection)
graspd_test(labelled_cloud_test SOURCES labelled_cloud_test.cc DEPS graspd_core_detection)

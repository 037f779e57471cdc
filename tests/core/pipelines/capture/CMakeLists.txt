# Pipeline D on hand-built captures, and the real fox capture end to end (needs
# graspd_test_phone_capture in tests/core/capture/CMakeLists.txt).
graspd_test(capture_pipeline_test SOURCES capture_pipeline_test.cc DEPS graspd_core_pipeline_capture)
if(TARGET graspd_test_phone_capture)
  graspd_test(core_capture_pipeline_fox_test SOURCES capture_pipeline_fox_test.cc
              DEPS graspd_core_pipeline_capture graspd_test_phone_capture)
endif()

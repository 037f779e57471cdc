# Tests of pipeline D's stages, and the fox capture loader the capture tests share.
add_library(graspd_test_phone_capture STATIC ${GRASPD_ROOT}/tests/support/phone_capture.cc)
target_link_libraries(graspd_test_phone_capture PUBLIC graspd_test_support
                      graspd_core_capture_files graspd_core_capture_sfm)
graspd_target_warnings(graspd_test_phone_capture)

add_subdirectory(sfm)
add_subdirectory(files)

# Tests of pipeline D part 2 (graspd_core_capture).
graspd_test(core_capture_cleaning_test
  SOURCES knn_outlier_filter_test.cc virtual_views_test.cc virtual_depth_camera_test.cc
          multi_view_planner_test.cc
  DEPS graspd_core_capture)


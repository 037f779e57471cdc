# Tests of pipeline D's sparse reconstruction.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

graspd_test(triangulation_test SOURCES triangulation_test.cc DEPS graspd_core_capture_sfm)

graspd_test(sfm_synthetic_test SOURCES sfm_synthetic_test.cc
            DEPS graspd_core_capture_sfm opencv_core opencv_imgproc)
target_include_directories(sfm_synthetic_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

graspd_test(sfm_fox_test SOURCES sfm_fox_test.cc
            DEPS graspd_core_capture_sfm graspd_test_phone_capture)


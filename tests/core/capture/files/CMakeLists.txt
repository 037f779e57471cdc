# Tests of the capture file readers.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)

graspd_test(capture_files_test SOURCES capture_files_test.cc
            DEPS graspd_core_capture_files opencv_core opencv_imgcodecs)
target_include_directories(capture_files_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

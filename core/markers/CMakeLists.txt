# ArUco marker detection and pose (OpenCV aruco; OpenCV stays in the .cc files
# and the internal aruco_dictionary.h).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)

graspd_library(graspd_core_markers
  SOURCES
    aruco_dictionary.cc
    aruco_marker_tracker.cc
    camera_model.cc
    gray_image.cc
  PUBLIC_DEPS graspd_core_common
  PRIVATE_DEPS graspd_core_io opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d
               opencv_aruco)
target_include_directories(graspd_core_markers SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

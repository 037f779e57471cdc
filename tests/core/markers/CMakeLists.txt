# core/markers tests. OpenCV appears directly where it is the oracle (grey
# decode, drawing and projecting markers).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)
set(GRASPD_MARKER_TEST_DEPS graspd_core_markers opencv_core opencv_imgproc opencv_imgcodecs
    opencv_calib3d opencv_aruco)

foreach(t camera_model_test gray_image_test aruco_marker_tracker_test aruco_synthetic_pose_test
          aruco_charuco_photos_test)
  graspd_test(${t} SOURCES ${t}.cc DEPS ${GRASPD_MARKER_TEST_DEPS})
  target_include_directories(${t} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
endforeach()

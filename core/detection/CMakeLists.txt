# CNN object detection (YOLO on OpenCV DNN) and cutting detections out of
# organized clouds. OpenCV stays in the .cc files.
find_package(OpenCV REQUIRED COMPONENTS core imgproc dnn)

graspd_library(graspd_core_detection
  SOURCES
    labelled_cloud.cc
    target_in_frame.cc
    model_files.cc
    object_detector.cc
    yolo_output_decoder.cc
  PUBLIC_DEPS graspd_core_cloud graspd_core_common graspd_core_io
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_dnn)
target_include_directories(graspd_core_detection SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

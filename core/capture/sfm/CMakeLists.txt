# Pipeline D, part 1: sparse reconstruction from frames with known poses, and
# the capture vocabulary (capture_types.h).
find_package(OpenCV REQUIRED COMPONENTS core imgproc features2d calib3d)

graspd_library(graspd_core_capture_sfm
  SOURCES
    feature_matching.cc
    sfm_frame_pairs.cc
    sfm_side_points.cc
    sparse_reconstruction.cc
    track_builder.cc
    triangulation.cc
  PUBLIC_DEPS graspd_core_cloud graspd_core_common graspd_core_io
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_features2d opencv_calib3d)
target_include_directories(graspd_core_capture_sfm SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# Pipeline C: generative depth-image grasp planners (the ONNX network runner on
# OpenCV DNN, described by a model card, and an analytic planner), the Cornell
# rectangle metric and sample reader. OpenCV and yaml-cpp stay in .cc files
# (and the internal depth_cv.h / analytic_maps.h).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs photo dnn)
find_package(yaml-cpp REQUIRED)

graspd_library(graspd_core_generative
  SOURCES
    analytic_depth_planner.cc
    analytic_maps.cc
    cornell_eval.cc
    cornell_sample.cc
    depth_checks.cc
    depth_cv.cc
    generative_planner.cc
    grasp_lift.cc
    map_grasps.cc
    model_card.cc
    peak_search.cc
    plan_region.cc
    rectangle_metric.cc
  PUBLIC_DEPS graspd_core_common graspd_core_grasp graspd_core_io Eigen3::Eigen
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs opencv_photo opencv_dnn yaml-cpp)
target_include_directories(graspd_core_generative SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

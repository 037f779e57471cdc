# Tests of core/generative.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

graspd_test(core_generative_test
  SOURCES rectangle_metric_test.cc peak_search_test.cc cornell_sample_test.cc model_card_test.cc
          analytic_depth_planner_test.cc generative_planner_test.cc
  DEPS graspd_core_generative opencv_core opencv_imgproc)
target_include_directories(core_generative_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# The Cornell scores (about 10 s: 50 GR-ConvNet forward passes).
graspd_test(core_generative_cornell_score_test SOURCES cornell_score_test.cc
            DEPS graspd_core_generative)

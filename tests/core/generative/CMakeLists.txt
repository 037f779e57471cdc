# Tests of core/generative.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

graspd_test(core_generative_cornell_score_test SOURCES cornell_score_test.cc
            DEPS graspd_core_generative)
target_compile_definitions(core_generative_cornell_score_test PRIVATE
                           GRASPD_SOURCE_DIR="${GRASPD_ROOT}")

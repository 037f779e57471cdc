# Pipeline E per-frame benchmark; include()d from bench/CMakeLists.txt, which
# has already found benchmark.
# The full-frame case renders its marker images with the tests' synthetic renderer.
add_executable(demonstration_bench ${CMAKE_CURRENT_LIST_DIR}/demonstration_bench.cc
               ${GRASPD_ROOT}/tests/server/demonstration/marker_scene.cc)
target_link_libraries(demonstration_bench PRIVATE graspd_test_support)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)
target_include_directories(demonstration_bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(demonstration_bench PRIVATE graspd_core_pipeline_demonstration graspd_core_markers
                      graspd_core_mesh opencv_aruco opencv_calib3d opencv_imgproc opencv_imgcodecs
                      benchmark::benchmark)
graspd_target_warnings(demonstration_bench)

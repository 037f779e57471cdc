# Pipeline C benchmark (generative network runner, analytic planner, peak
# search); include()d from bench/CMakeLists.txt, which has already found benchmark.
add_executable(generative_bench ${CMAKE_CURRENT_LIST_DIR}/generative_bench.cc)
target_link_libraries(generative_bench PRIVATE graspd_test_support)
find_package(OpenCV REQUIRED COMPONENTS core imgproc dnn)
target_include_directories(generative_bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(generative_bench PRIVATE graspd_core_generative opencv_dnn opencv_imgproc
                      opencv_core benchmark::benchmark)
graspd_target_warnings(generative_bench)

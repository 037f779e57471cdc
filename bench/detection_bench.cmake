# Pipeline B detector benchmark; include()d from bench/CMakeLists.txt, which
# has already found benchmark.
add_executable(detection_bench ${CMAKE_CURRENT_LIST_DIR}/detection_bench.cc)
target_link_libraries(detection_bench PRIVATE graspd_test_support)
target_link_libraries(detection_bench PRIVATE graspd_core_detection graspd_core_io
                      benchmark::benchmark)
graspd_target_warnings(detection_bench)

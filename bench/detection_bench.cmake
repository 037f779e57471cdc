# Pipeline B detector benchmark; include()d from bench/CMakeLists.txt, which
# has already found benchmark.
add_executable(detection_bench ${CMAKE_CURRENT_LIST_DIR}/detection_bench.cc)
target_compile_definitions(detection_bench PRIVATE GRASPD_SOURCE_DIR="${GRASPD_ROOT}")
target_link_libraries(detection_bench PRIVATE graspd_core_detection graspd_core_io
                      benchmark::benchmark)
graspd_target_warnings(detection_bench)

# Pipeline E per-frame benchmark; include()d from bench/CMakeLists.txt, which
# has already found benchmark.
add_executable(demonstration_bench ${CMAKE_CURRENT_LIST_DIR}/demonstration_bench.cc)
target_compile_definitions(demonstration_bench PRIVATE GRASPD_SOURCE_DIR="${GRASPD_ROOT}")
target_link_libraries(demonstration_bench PRIVATE graspd_core_demonstration benchmark::benchmark)
graspd_target_warnings(demonstration_bench)

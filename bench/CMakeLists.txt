find_package(benchmark REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common io search kdtree filters segmentation sample_consensus)

add_executable(plan_bench plan_bench.cc)
target_include_directories(plan_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(plan_bench PRIVATE GRASPD_SOURCE_DIR="${GRASPD_ROOT}")
target_link_libraries(plan_bench PRIVATE graspd_core_planning graspd_core_io ${PCL_LIBRARIES}
                      benchmark::benchmark)
graspd_target_warnings(plan_bench)
include(${CMAKE_CURRENT_SOURCE_DIR}/demonstration_bench.cmake)

# Pipeline B segmentation benchmark; include()d from bench/CMakeLists.txt,
# which has already found benchmark and PCL (the baselines use PCL directly).
add_executable(segmentation_bench ${CMAKE_CURRENT_LIST_DIR}/segmentation_bench.cc)
target_link_libraries(segmentation_bench PRIVATE graspd_test_support)
target_compile_definitions(segmentation_bench PRIVATE ${PCL_DEFINITIONS})
target_include_directories(segmentation_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(segmentation_bench PRIVATE graspd_core_object_segmentation graspd_core_io
                      ${PCL_LIBRARIES} benchmark::benchmark)
graspd_target_warnings(segmentation_bench)

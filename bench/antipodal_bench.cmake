# Antipodal grasp sampler (pipeline B) on the GPD tutorial clouds, with PCL's
# NormalEstimation as the in-run baseline for the normals stage; include()d
# from bench/CMakeLists.txt, which has already found benchmark.
find_package(PCL 1.13 REQUIRED COMPONENTS common search kdtree features)
add_executable(antipodal_bench ${CMAKE_CURRENT_LIST_DIR}/antipodal_bench.cc)
target_link_libraries(antipodal_bench PRIVATE graspd_test_support)
target_include_directories(antipodal_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(antipodal_bench PRIVATE graspd_core_antipodal graspd_core_mesh
                      graspd_core_segmentation graspd_core_io ${PCL_LIBRARIES} benchmark::benchmark)
graspd_target_warnings(antipodal_bench)

# Pipeline D benchmarks: kNN outlier removal against PCL on the same cloud, and
# the fox capture's stages; include()d from bench/CMakeLists.txt (benchmark
# already found). The fox part needs the tests' loader (graspd_test_phone_capture).
if(TARGET graspd_core_capture)
  find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree filters)
  add_executable(capture_bench ${CMAKE_CURRENT_LIST_DIR}/capture_bench.cc)
  target_link_libraries(capture_bench PRIVATE graspd_test_support)
  target_include_directories(capture_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(capture_bench PRIVATE graspd_core_pipeline_capture graspd_core_io ${PCL_LIBRARIES}
                        benchmark::benchmark)
  if(TARGET graspd_test_phone_capture)
    target_compile_definitions(capture_bench PRIVATE GRASPD_CAPTURE_BENCH_FOX)
    target_link_libraries(capture_bench PRIVATE graspd_test_phone_capture)
  endif()
  graspd_target_warnings(capture_bench)
endif()

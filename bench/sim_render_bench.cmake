# The simulated depth camera (sim/render): one 640x480 frame of a 5-object YCB pile with the
# structured-light sensor model, on 1 and 2 threads; include()d from bench/CMakeLists.txt, which
# has already found benchmark.
add_executable(sim_render_bench ${CMAKE_CURRENT_LIST_DIR}/sim_render_bench.cc)
target_link_libraries(sim_render_bench PRIVATE graspd_test_support)
target_link_libraries(sim_render_bench PRIVATE graspd_sim_render graspd_core_mesh
                      benchmark::benchmark)
graspd_target_warnings(sim_render_bench)

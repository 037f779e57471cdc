add_subdirectory(render)
add_subdirectory(objects)
add_subdirectory(physics)
add_subdirectory(protocol)
add_subdirectory(bench_tool)

# The physics benchmark end to end through a real graspd (scripts/sim_bench_smoke.sh).
if(TARGET graspd AND TARGET graspd-sim-bench)
  add_test(NAME sim_bench_smoke_test
           COMMAND bash ${GRASPD_ROOT}/scripts/sim_bench_smoke.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(sim_bench_smoke_test PROPERTIES
    TIMEOUT 600
    ENVIRONMENT "GRASPD_BIN=$<TARGET_FILE:graspd>;SIM_BENCH_BIN=$<TARGET_FILE:graspd-sim-bench>")
endif()

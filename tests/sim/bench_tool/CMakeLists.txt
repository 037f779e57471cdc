foreach(name service_planner bench_options bench_report)
  graspd_test(sim_${name}_test SOURCES ${name}_test.cc DEPS graspd_sim_bench)
endforeach()

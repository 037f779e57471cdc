foreach(name grasp_execution scene_generator clutter_removal)
  graspd_test(sim_${name}_test SOURCES ${name}_test.cc DEPS graspd_sim_protocol)
endforeach()

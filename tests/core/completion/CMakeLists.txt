graspd_test(core_completion_test SOURCES free_space_map_test.cc support_extrusion_test.cc
            DEPS graspd_core_completion)

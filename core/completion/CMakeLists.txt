graspd_library(graspd_core_completion SOURCES free_space_map.cc support_extrusion.cc PUBLIC_DEPS
                   graspd_core_common PRIVATE_DEPS graspd_core_segmentation)

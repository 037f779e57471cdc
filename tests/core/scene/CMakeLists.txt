graspd_test(core_scene_test
  SOURCES ray_cast_test.cc synthetic_tabletop_scene_test.cc
  DEPS graspd_core_scene)

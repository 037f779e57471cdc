# graspd_core_scene: the synthetic tabletop (ray-cast depth camera) used by the
# demo, graspctl --example and tests. Eigen only.
graspd_library(graspd_core_scene
  SOURCES ray_cast.cc synthetic_tabletop_scene.cc scene_config_validation.cc
  PUBLIC_DEPS graspd_core_cloud graspd_core_common Eigen3::Eigen)

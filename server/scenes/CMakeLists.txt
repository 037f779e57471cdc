# Uploaded scenes with limits and reservations.
graspd_library(graspd_server_scene_store
  SOURCES scene_store.cc
  PUBLIC_DEPS graspd_core_cloud graspd_core_common graspd_server_config)

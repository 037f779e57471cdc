# graspd_sim_protocol: seeded scenes, the execution of one grasp and the clutter-removal round.
graspd_library(graspd_sim_protocol
  SOURCES scene_generator.cc grasp_execution.cc clutter_removal.cc
  PUBLIC_DEPS graspd_core_common graspd_sim_physics graspd_sim_render graspd_sim_objects graspd_core_grasp Eigen3::Eigen)

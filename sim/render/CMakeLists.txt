# The simulated depth + RGB camera: an Embree 3 ray-cast with a structured-light sensor model.
# Embree is a private dependency: it never appears in a public header.
find_package(embree 3 REQUIRED)
graspd_library(graspd_sim_render
  SOURCES
    depth_renderer.cc
    embree_check.cc
    look_at.cc
    sensor_noise.cc
  PUBLIC_DEPS graspd_core_mesh graspd_core_common Eigen3::Eigen
  PRIVATE_DEPS embree Threads::Threads)

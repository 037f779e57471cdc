# graspd_sim_physics: the Bullet world (table, objects, static boxes) and the parallel-jaw hand.
# Double-precision Bullet (Debian's bullet-float64): millimetre contacts on a metre-scale table.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
graspd_library(graspd_sim_physics
  SOURCES physics_world.cc parallel_jaw_hand.cc
  PUBLIC_DEPS graspd_sim_objects graspd_core_grasp graspd_core_common Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::BULLET)

# BVH motion capture: reader, forward kinematics, fingertips, rigid-body tracks.
graspd_library(graspd_core_mocap
  SOURCES
    bvh_fingertips.cc
    bvh_kinematics.cc
    bvh_reader.cc
    bvh_tokens.cc
  PUBLIC_DEPS graspd_core_common)

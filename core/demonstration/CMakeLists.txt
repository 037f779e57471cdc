# Grasp and contact maps from a demonstration (docs/architecture.md, Pipeline E): per-frame
# fingertip and part-to-part radius searches over kd-trees built once per part.
graspd_library(graspd_core_demonstration
  SOURCES
    contact_map.cc
    part_contact.cc
  PUBLIC_DEPS graspd_core_common graspd_core_mesh)

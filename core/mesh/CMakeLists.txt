# Triangle meshes (OBJ, PLY, STL), surface sampling, a static kd-tree and the
# PCA surface normals over it (shared by core/antipodal and core/object_segmentation).
# The PLY reader reuses core/io's PLY header parser and body sources.
graspd_library(graspd_core_mesh
  SOURCES
    obj_reader.cc
    ply_mesh_reader.cc
    point_kd_tree.cc
    stl_reader.cc
    surface_normals.cc
    surface_sampler.cc
    text_vertex.cc
    triangle_mesh.cc
  PUBLIC_DEPS graspd_core_common
  PRIVATE_DEPS graspd_core_io)

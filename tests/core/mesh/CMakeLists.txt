# core/mesh tests: hand-made meshes per format, the shared real meshes,
# corrupt input, sampling statistics and the kd-tree against brute force.
foreach(name obj_reader ply_mesh_reader stl_reader real_mesh corrupt_mesh surface_sampler
             point_kd_tree)
  graspd_test(${name}_test SOURCES ${name}_test.cc DEPS graspd_core_mesh)
endforeach()

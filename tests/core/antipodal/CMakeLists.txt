# Tests of core/antipodal: hand-built scenes, the GPD tutorial clouds, and
# PCL's NormalEstimation as the oracle for core/mesh's normals and curvature (shared
# with object segmentation).
graspd_test(antipodal_grasp_sampler_test SOURCES antipodal_grasp_sampler_test.cc
  DEPS graspd_core_antipodal)
graspd_test(antipodal_real_clouds_test SOURCES antipodal_real_clouds_test.cc
  DEPS graspd_core_antipodal graspd_core_segmentation graspd_test_clouds)
graspd_test(grasp_ranking_test SOURCES grasp_ranking_test.cc DEPS graspd_core_antipodal)

find_package(PCL 1.13 REQUIRED COMPONENTS common search kdtree features)
graspd_test(surface_normals_test SOURCES surface_normals_test.cc
  DEPS graspd_core_antipodal graspd_core_mesh graspd_core_segmentation graspd_test_clouds
       graspd_pcl_oracle ${PCL_LIBRARIES})

# Tests of core/object_segmentation: hand-built primitives with known answers
# (primitive_clouds.h), the GPD tutorial clouds for real data, PCL's
# SACSegmentation as the oracle for the real table plane.
set(object_segmentation_test_deps graspd_core_object_segmentation graspd_test_clouds)

graspd_test(planar_segmenter_test SOURCES planar_segmenter_test.cc
  DEPS ${object_segmentation_test_deps} graspd_pcl_oracle)
graspd_test(horizontal_plane_segmenter_test SOURCES horizontal_plane_segmenter_test.cc
  DEPS ${object_segmentation_test_deps} graspd_pcl_oracle)
graspd_test(vertical_plane_handle_segmenter_test SOURCES vertical_plane_handle_segmenter_test.cc
  DEPS ${object_segmentation_test_deps})
graspd_test(tabletop_segmenter_test SOURCES tabletop_segmenter_test.cc
  DEPS ${object_segmentation_test_deps})
graspd_test(cylinder_segmenter_test SOURCES cylinder_segmenter_test.cc
  DEPS ${object_segmentation_test_deps} graspd_pcl_oracle)
graspd_test(sphere_segmenter_test SOURCES sphere_segmenter_test.cc
  DEPS ${object_segmentation_test_deps})
graspd_test(region_growing_segmenter_test SOURCES region_growing_segmenter_test.cc
  DEPS ${object_segmentation_test_deps})
graspd_test(object_segmenter_test SOURCES object_segmenter_test.cc
  DEPS ${object_segmentation_test_deps})
graspd_test(class_method_table_test SOURCES class_method_table_test.cc
  DEPS graspd_core_object_segmentation)
graspd_test(parallel_segmentation_test SOURCES parallel_segmentation_test.cc
  DEPS ${object_segmentation_test_deps})

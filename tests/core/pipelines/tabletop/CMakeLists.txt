# Pipeline A against PCL's segmentation as the oracle.
graspd_test(tabletop_planner_test SOURCES tabletop_planner_test.cc
  DEPS graspd_core_pipeline_tabletop graspd_test_clouds graspd_pcl_oracle)
graspd_test(tabletop_auto_test SOURCES tabletop_auto_test.cc DEPS graspd_core_pipeline_tabletop)

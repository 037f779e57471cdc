#Tests of core / antipodal : hand - built scenes, the GPD tutorial clouds, and
#PCL's NormalEstimation as the oracle for the normals.
graspd_test(
    antipodal_grasp_sampler_test SOURCES antipodal_grasp_sampler_test.cc DEPS graspd_core_antipodal)
    graspd_test(antipodal_real_clouds_test SOURCES antipodal_real_clouds_test.cc DEPS
                    graspd_core_antipodal graspd_core_segmentation graspd_test_clouds)

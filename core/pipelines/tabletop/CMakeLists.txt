#Pipeline A : a cloud → support plane → clusters → boxes → box rule or antipodal grasps.
graspd_library(
    graspd_core_pipeline_tabletop SOURCES tabletop_planner.cc tabletop_antipodal.cc PUBLIC_DEPS
        graspd_core_cloud graspd_core_common graspd_core_grasp graspd_core_antipodal
            graspd_core_completion PRIVATE_DEPS graspd_core_planning graspd_core_segmentation)

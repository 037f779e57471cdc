#Pipeline B's orchestration: detection → labelled clouds → segmentation →
#collision boxes → antipodal grasps.
graspd_library(graspd_core_detection_planning SOURCES detection_planner.cc PUBLIC_DEPS
                   graspd_core_detection graspd_core_object_segmentation graspd_core_antipodal
                       graspd_core_planning graspd_core_io PRIVATE_DEPS graspd_core_segmentation)

# Pipeline B's class-aware segmentation: eight methods (one unit each), the
# class → method table compiled in from config/coco_segmentation_methods.yaml,
# and parallel segmentation of a frame's labelled clouds (TBB).
find_package(PCL 1.13 REQUIRED COMPONENTS common search kdtree segmentation sample_consensus)
find_package(yaml-cpp REQUIRED)
find_package(TBB REQUIRED)

# The table is data, not code: its YAML text becomes a raw string literal at
# configure time, and editing the YAML re-runs the configure step.
set(GRASPD_CLASS_TABLE_SOURCE config/coco_segmentation_methods.yaml)
set(class_table_yaml_path ${GRASPD_ROOT}/${GRASPD_CLASS_TABLE_SOURCE})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${class_table_yaml_path})
file(READ ${class_table_yaml_path} GRASPD_CLASS_TABLE_YAML)
string(FIND "${GRASPD_CLASS_TABLE_YAML}" ")graspd_yaml\"" class_table_delimiter)
if(NOT class_table_delimiter EQUAL -1)
  message(FATAL_ERROR "${class_table_yaml_path} contains the raw-string delimiter")
endif()
configure_file(builtin_class_table.cc.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_class_table.cc @ONLY)

graspd_library(graspd_core_object_segmentation
  SOURCES
    ${CMAKE_CURRENT_BINARY_DIR}/builtin_class_table.cc
    class_method_table.cc
    cylinder_segmenter.cc
    horizontal_plane_segmenter.cc
    method_input.cc
    object_segmenter.cc
    parallel_segmentation.cc
    planar_segmenter.cc
    region_growing_segmenter.cc
    sac_cylinder_fit.cc
    sac_plane_fit.cc
    sac_sphere_fit.cc
    segmentation_method.cc
    sphere_segmenter.cc
    tabletop_segmenter.cc
    vertical_plane_handle_segmenter.cc
  # parallel_segmentation.h segments core/detection's labelled clouds.
  PUBLIC_DEPS graspd_core_cloud graspd_core_common graspd_core_detection
  PRIVATE_DEPS graspd_core_mesh graspd_core_segmentation ${PCL_LIBRARIES} yaml-cpp TBB::tbb)
target_include_directories(graspd_core_object_segmentation SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(graspd_core_object_segmentation PRIVATE ${PCL_DEFINITIONS})

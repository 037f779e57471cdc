# Object model registration over time (pipeline B): PCL ICP / GICP behind a
# PCL-free internal interface (icp_matcher.h); PCL stays in icp_matcher.cc.
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search registration)

graspd_library(graspd_core_registration
  SOURCES object_model_builder.cc icp_matcher.cc voxel_model.cc
  PUBLIC_DEPS graspd_core_cloud graspd_core_common
  PRIVATE_DEPS graspd_core_segmentation ${PCL_LIBRARIES})
target_include_directories(graspd_core_registration SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(graspd_core_registration PRIVATE ${PCL_DEFINITIONS})
# GCC 12 reports a false -Warray-bounds inside PCL's SVD transformation
# estimation (an Eigen packet load of a 3-vector, inlined into this file).
set_source_files_properties(icp_matcher.cc PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)

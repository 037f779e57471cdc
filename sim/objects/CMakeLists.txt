# graspd_sim_objects: object sets in the layout of ../shared/data/meshes/ycb (URDF mass and
# friction, convex collision pieces, mass properties, visual mesh and colour for the renderer).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
graspd_library(graspd_sim_objects
  SOURCES object_set.cc urdf_fields.cc mass_properties.cc visual_obj.cc
  PUBLIC_DEPS graspd_sim_render graspd_core_mesh graspd_core_common Eigen3::Eigen
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(graspd_sim_objects SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

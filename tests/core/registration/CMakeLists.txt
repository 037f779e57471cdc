# Tests of core/registration. OpenCV only to read the RGB-D frames' files.
graspd_test(object_model_builder_test SOURCES object_model_builder_test.cc
  DEPS graspd_core_registration)

find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
graspd_test(object_model_builder_rgbd_test SOURCES object_model_builder_rgbd_test.cc
  DEPS graspd_core_registration graspd_core_io opencv_core opencv_imgcodecs)
target_include_directories(object_model_builder_rgbd_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# Where min_agreement lies (issue 25): rendered YCB tabletops (the physics benchmark's depth camera
# and object sets, sim/) and the real room frames, through the builder.
graspd_test(object_model_agreement_test SOURCES object_model_agreement_test.cc
  DEPS graspd_core_registration graspd_sim_objects graspd_sim_render opencv_core opencv_imgcodecs)
target_include_directories(object_model_agreement_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

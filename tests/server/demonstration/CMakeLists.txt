# DemonstrationService tests against a real graspd on loopback.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)

# Synthetic marker scenes and a stream driver, shared with tests/client.
add_library(graspd_demonstration_test_support STATIC marker_scene.cc assembly_scene.cc
                                                     demonstration_stream.cc)
target_include_directories(graspd_demonstration_test_support SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(graspd_demonstration_test_support
  PUBLIC graspd_proto graspd_core_common graspd_core_mesh
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d opencv_aruco)
graspd_target_warnings(graspd_demonstration_test_support)

graspd_test(airplane_assembly_test SOURCES airplane_assembly_test.cc
            DEPS graspd_server_test_support graspd_demonstration_test_support)
graspd_test(manipnet_cup_test SOURCES manipnet_cup_test.cc
            DEPS graspd_server_test_support graspd_demonstration_test_support graspd_core_mocap)
graspd_test(demonstration_errors_test SOURCES demonstration_errors_test.cc
            DEPS graspd_server_test_support graspd_demonstration_test_support)

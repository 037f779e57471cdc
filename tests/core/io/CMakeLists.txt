# core/io tests. PCL appears only in pcl_oracle_test, as the reference
# implementation; OpenCV in rgbd_image_test, to decode images independently.
graspd_test(lzf_test SOURCES lzf_test.cc DEPS graspd_core_io)
graspd_test(pcd_reader_test SOURCES pcd_reader_test.cc DEPS graspd_core_io)
graspd_test(pcd_writer_test SOURCES pcd_writer_test.cc DEPS graspd_core_io)
graspd_test(ply_test SOURCES ply_test.cc DEPS graspd_core_io)
graspd_test(cloud_file_test SOURCES cloud_file_test.cc DEPS graspd_core_io)
graspd_test(corrupt_input_test SOURCES corrupt_input_test.cc DEPS graspd_core_io)
graspd_test(packed_cloud_test SOURCES packed_cloud_test.cc DEPS graspd_core_io)

find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
graspd_test(rgbd_image_test SOURCES rgbd_image_test.cc
            DEPS graspd_core_io opencv_core opencv_imgcodecs)
target_include_directories(rgbd_image_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

find_package(PCL 1.13 REQUIRED COMPONENTS common io)
graspd_test(pcl_oracle_test SOURCES pcl_oracle_test.cc DEPS graspd_core_io ${PCL_LIBRARIES})
target_include_directories(pcl_oracle_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(pcl_oracle_test PRIVATE ${PCL_DEFINITIONS})
graspd_test(decode_limits_test SOURCES decode_limits_test.cc DEPS graspd_core_io)

# Cloud file formats (PCD, PLY), packed point records and RGB-D images.
# OpenCV decodes PNG/JPEG only; PCL is used by the tests as an oracle, never here.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)

graspd_library(graspd_core_io
  SOURCES
    cloud_file.cc
    decode_limits.cc
    image_header.cc
    lzf.cc
    packed_cloud.cc
    pcd_ascii.cc
    pcd_binary.cc
    pcd_header.cc
    pcd_reader.cc
    pcd_writer.cc
    ply_header.cc
    ply_reader.cc
    ply_writer.cc
    rgbd_image.cc
  PUBLIC_DEPS graspd_core_cloud graspd_core_common
  PRIVATE_DEPS opencv_core opencv_imgcodecs)
target_include_directories(graspd_core_io SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# The capture file readers: transforms.json, ARKit-style capture.json.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json REQUIRED)

graspd_library(graspd_core_capture_files
  SOURCES capture_files.cc capture_files_arkit.cc capture_files_json.cc capture_files_load.cc
  PUBLIC_DEPS graspd_core_common graspd_core_io graspd_core_capture_sfm
  PRIVATE_DEPS nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(graspd_core_capture_files SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# GCC's -Wnull-dereference fires inside nlohmann/json's inlined iterators
# (a false positive in a third-party header that SYSTEM cannot silence, since
# the warning is reported at the point of inlining).
target_compile_options(graspd_core_capture_files PRIVATE -Wno-null-dereference)

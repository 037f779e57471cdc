# Pipeline D's stages: sparse reconstruction (sfm/), capture files (files/), and
# the cleaning and multi-view planning below.
add_subdirectory(sfm)
add_subdirectory(files)

# Pipeline D, part 2: cleaning of the reconstructed cloud (kNN outliers,
# ground plane, the object), the virtual depth camera and its views, and
# multi-view grasp planning (graspd_core_capture; ReconstructCapture end to end
# is core/pipelines/capture).
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(TBB REQUIRED)

graspd_library(graspd_core_capture
  SOURCES
    ground_object_extractor.cc
    knn_outlier_filter.cc
    multi_view_planner.cc
    virtual_depth_camera.cc
    virtual_views.cc
  PUBLIC_DEPS graspd_core_cloud graspd_core_common graspd_core_io graspd_core_grasp graspd_core_generative
              graspd_core_capture_sfm
  PRIVATE_DEPS graspd_core_segmentation graspd_core_antipodal opencv_core opencv_imgproc
               TBB::tbb)
target_include_directories(graspd_core_capture SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

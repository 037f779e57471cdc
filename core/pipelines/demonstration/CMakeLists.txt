# Pipeline E: camera images (markers) or motion capture for the parts, glove
# samples for the fingertips → poses joined per frame → contacts → contact maps.
graspd_library(graspd_core_pipeline_demonstration
  SOURCES demonstration_analyzer.cc demonstration_validation.cc demonstration_session.cc
          glove_track.cc
  PUBLIC_DEPS graspd_core_common graspd_core_mesh graspd_core_demonstration graspd_core_markers)

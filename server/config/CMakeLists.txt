# ServerConfig, its sections' validation, its YAML file and its command-line flags.
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

graspd_library(graspd_server_config
  SOURCES server_config.cc config_sections.cc config_fields.cc config_deprecated_keys.cc
          config_yaml.cc config_cli.cc
  PUBLIC_DEPS graspd_core_common graspd_core_grasp graspd_core_pipeline_tabletop
              graspd_core_pipeline_demonstration graspd_core_detection
              graspd_core_object_segmentation graspd_core_antipodal graspd_core_registration
              graspd_core_tracking graspd_core_generative
  PRIVATE_DEPS yaml-cpp CLI11::CLI11)

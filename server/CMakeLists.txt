# server/: the gRPC services. validate → convert → call core → convert.
find_package(gRPC CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)

# ServerConfig, its YAML file and its command-line flags.
graspd_library(graspd_server_config
  SOURCES server_config.cc config_sections.cc config_fields.cc config_deprecated_keys.cc
          config_yaml.cc config_cli.cc
  PUBLIC_DEPS graspd_core_pipeline_demonstration graspd_core_common graspd_core_grasp graspd_core_pipeline_tabletop graspd_core_detection
              graspd_core_object_segmentation graspd_core_antipodal graspd_core_registration
              graspd_core_tracking graspd_core_generative
  PRIVATE_DEPS yaml-cpp CLI11::CLI11)

# Structured (text / JSON lines) logging.
graspd_library(graspd_server_logging
  SOURCES structured_logger.cc
  PUBLIC_DEPS graspd_server_config
  PRIVATE_DEPS spdlog::spdlog nlohmann_json::nlohmann_json)

# Bounded planning worker pool (admission control).
graspd_library(graspd_server_pool
  SOURCES planning_worker_pool.cc
  PUBLIC_DEPS graspd_core_common Threads::Threads)

# Gives freed heap back to the kernel once the pool has been idle (graspd main).
graspd_library(graspd_server_idle_trim
  SOURCES idle_memory_trimmer.cc
  PUBLIC_DEPS Threads::Threads)

# Uploaded scenes with limits and reservations.
graspd_library(graspd_server_scene_store
  SOURCES scene_store.cc
  PUBLIC_DEPS graspd_core_cloud graspd_core_common graspd_server_config)

# proto ↔ core conversions, validation and the ErrorCode → gRPC status mapping.
graspd_library(graspd_server_conversion
  SOURCES status_mapping.cc plan_request_conversion.cc plan_response_conversion.cc
          scene_decoding.cc
  PUBLIC_DEPS graspd_core_cloud graspd_core_detection graspd_core_object_segmentation graspd_core_common graspd_proto graspd_proto_convert graspd_core_io graspd_core_pipeline_tabletop
              graspd_core_arms graspd_server_config graspd_server_scene_store)

# Models loaded at start-up (detector, segmentation table, depth planners).
graspd_library(graspd_server_models
  SOURCES pipeline_models.cc
  PUBLIC_DEPS graspd_core_common graspd_server_config graspd_core_detection graspd_core_object_segmentation
              graspd_core_generative)

# Per-call plumbing every service shares: request ids and the one log line per call.
graspd_library(graspd_server_calls
  SOURCES request_id.cc call_log.cc
  PUBLIC_DEPS graspd_server_logging graspd_proto gRPC::grpc++
  PRIVATE_DEPS graspd_server_conversion)

# DemonstrationService (pipeline E).
add_subdirectory(demonstration)

# CaptureService (pipeline D).
add_subdirectory(capture)

# TLS credentials, token checks and client identity.
add_subdirectory(security)

# Service limits (admission tickets, idle sessions) and Prometheus metrics.
add_subdirectory(limits)
add_subdirectory(metrics)

# The planning service, its call reactors and the GraspdServer that hosts every service.
graspd_library(graspd_server_lib
  SOURCES plan_grasps_reactor.cc plan_pipelines.cc pipeline_configs.cc target_finder.cc
          object_model_session.cc
          track_grasp_session.cc upload_scene_reactor.cc grasp_planning_service.cc
          graspd_server.cc robot/robot_registry.cc robot/attach_reactor.cc robot/pick_reactor.cc
          robot/robot_service.cc
  PUBLIC_DEPS graspd_core_io graspd_core_detection graspd_core_object_segmentation graspd_core_common graspd_server_calls graspd_server_conversion graspd_server_pool
              graspd_server_scene_store graspd_server_logging graspd_server_config graspd_proto
              graspd_server_models gRPC::grpc++ gRPC::grpc++_reflection graspd_server_demonstration
              graspd_server_security
              graspd_server_capture graspd_server_limits
  PRIVATE_DEPS graspd_proto_convert graspd_server_metrics graspd_core_pipeline_detection graspd_core_pipeline_generative
               graspd_core_pipeline_tabletop)

add_executable(graspd main.cc)
target_link_libraries(graspd PRIVATE graspd_server_lib graspd_server_idle_trim)
graspd_target_warnings(graspd)

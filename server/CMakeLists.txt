# server/: the gRPC services. validate -> convert -> call core -> convert. One
# library per folder; GraspdServer (graspd_server.h) hosts every service.
find_package(gRPC CONFIG REQUIRED)

add_subdirectory(config)
add_subdirectory(logging)
add_subdirectory(pool)
add_subdirectory(idle_trim)
add_subdirectory(scenes)
add_subdirectory(conversion)
add_subdirectory(models)
# TLS credentials, token checks and client identity.
add_subdirectory(security)
# Service limits (admission tickets, idle sessions) and Prometheus metrics.
add_subdirectory(limits)
add_subdirectory(metrics)
add_subdirectory(calls)
add_subdirectory(planning)
add_subdirectory(robot)
# DemonstrationService (pipeline E).
add_subdirectory(demonstration)
# CaptureService (pipeline D).
add_subdirectory(capture)

graspd_library(graspd_server_lib
  SOURCES graspd_server.cc
  PUBLIC_DEPS graspd_core_common graspd_server_calls graspd_server_config graspd_server_models
              graspd_server_pool graspd_server_scene_store
              graspd_server_planning graspd_server_robot graspd_server_demonstration
              graspd_server_capture graspd_server_security graspd_server_limits
              graspd_server_logging gRPC::grpc++ gRPC::grpc++_reflection
  PRIVATE_DEPS graspd_server_metrics)

add_executable(graspd main.cc)
target_link_libraries(graspd PRIVATE graspd_server_lib graspd_server_config graspd_server_idle_trim)
graspd_target_warnings(graspd)

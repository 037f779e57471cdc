# What every call shares: the service context, the stream reactors, request ids
# and the one log line per call.
find_package(gRPC CONFIG REQUIRED)

graspd_library(graspd_server_calls
  SOURCES request_id.cc call_log.cc
  PUBLIC_DEPS graspd_core_common graspd_server_config graspd_server_logging graspd_server_limits
              graspd_server_models graspd_server_pool graspd_server_scene_store
              graspd_server_conversion graspd_proto gRPC::grpc++)

# server/demonstration: DemonstrationService (pipeline E) — set-up conversion,
# the session joining markers, glove and analyzer, and the stream reactor.
graspd_library(graspd_server_demonstration
  SOURCES demonstration_setup.cc
          demonstration_response.cc demonstration_request.cc demonstration_stream.cc
          analyze_demonstration_reactor.cc demonstration_service.cc
  PUBLIC_DEPS graspd_core_common graspd_proto graspd_proto_convert graspd_core_pipeline_demonstration graspd_core_markers
              graspd_core_mesh
              graspd_core_io graspd_server_pool graspd_server_logging graspd_server_config
              graspd_server_scene_store graspd_server_limits gRPC::grpc++
  PRIVATE_DEPS graspd_server_conversion graspd_server_calls)

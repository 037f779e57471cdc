# proto <-> core conversions, validation and the ErrorCode -> gRPC status mapping.
find_package(gRPC CONFIG REQUIRED)

graspd_library(graspd_server_conversion
  SOURCES status_mapping.cc plan_request_conversion.cc plan_response_conversion.cc
          scene_decoding.cc
  PUBLIC_DEPS graspd_core_cloud graspd_core_common graspd_core_io graspd_core_detection
              graspd_core_object_segmentation graspd_core_pipeline_tabletop graspd_core_arms
              graspd_proto graspd_proto_convert graspd_server_config graspd_server_scene_store
              gRPC::grpc++)

# RobotService: bridges attach, picks run on them, emergency stops.
find_package(gRPC CONFIG REQUIRED)

graspd_library(graspd_server_robot
  SOURCES robot_registry.cc attach_reactor.cc pick_reactor.cc robot_service.cc
          disabled_robot_service.cc
  PUBLIC_DEPS graspd_core_common graspd_server_calls graspd_server_config
              graspd_server_conversion graspd_proto gRPC::grpc++
  PRIVATE_DEPS graspd_server_planning graspd_proto_convert graspd_server_security)

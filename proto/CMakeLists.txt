# graspd_proto: the generated C++ for graspd.v1. Health comes from gRPC's own
# default health service (server) and a generic stub (client), not generated here.
# Only server/ and client/ link it; core/ never sees protobuf.
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_program(GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)

set(GRASPD_PROTOS
  graspd/v1/geometry.proto
  graspd/v1/sensor.proto
  graspd/v1/grasp.proto
  graspd/v1/grasp_planning_service.proto
  graspd/v1/demonstration_service.proto
  graspd/v1/capture_service.proto
  graspd/v1/robot_service.proto)
set(GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${GEN_DIR})

set(GEN_SRCS)
foreach(proto ${GRASPD_PROTOS})
  string(REGEX REPLACE "\\.proto$" "" base ${proto})
  set(out ${GEN_DIR}/${base}.pb.cc ${GEN_DIR}/${base}.pb.h
          ${GEN_DIR}/${base}.grpc.pb.cc ${GEN_DIR}/${base}.grpc.pb.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND protobuf::protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR}
            --cpp_out=${GEN_DIR} --grpc_out=${GEN_DIR}
            --plugin=protoc-gen-grpc=${GRPC_CPP_PLUGIN}
            ${CMAKE_CURRENT_SOURCE_DIR}/${proto}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${proto}
    COMMENT "protoc ${proto}")
  list(APPEND GEN_SRCS ${GEN_DIR}/${base}.pb.cc ${GEN_DIR}/${base}.grpc.pb.cc)
endforeach()

add_library(graspd_proto STATIC ${GEN_SRCS} status_code_name.cc)
target_include_directories(graspd_proto SYSTEM PUBLIC ${GEN_DIR})
target_include_directories(graspd_proto PUBLIC ${GRASPD_ROOT})
target_link_libraries(graspd_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)

# API ↔ core conversions that both the server and the client need.
graspd_library(graspd_proto_convert
  SOURCES convert/packed_cloud_conversion.cc convert/rgbd_conversion.cc convert/pose_conversion.cc
  PUBLIC_DEPS graspd_core_common graspd_proto graspd_core_io)

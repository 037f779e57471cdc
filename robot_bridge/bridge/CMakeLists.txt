# graspd-bridge: the cell file, the arms (UR controller + gripper + safety), the
# pick job runner, the Attach session with graspd, and the executable.
find_package(gRPC CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

graspd_library(graspd_bridge_cell
  SOURCES cell_config.cc
  PUBLIC_DEPS graspd_core_common Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp)

graspd_library(graspd_bridge_app
  SOURCES bridge_arm.cc pick_job_spec.cc pick_job_runner.cc bridge_session.cc graspd_link.cc
  PUBLIC_DEPS graspd_bridge_cell graspd_proto graspd_proto_convert graspd_core_arms
              graspd_bridge_motion graspd_bridge_grippers graspd_bridge_ur_arm gRPC::grpc++)

add_executable(graspd-bridge bridge_main.cc)
target_link_libraries(graspd-bridge PRIVATE graspd_bridge_app CLI11::CLI11)
graspd_target_warnings(graspd-bridge)

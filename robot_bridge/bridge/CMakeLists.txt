# graspd-bridge: the arms (UR controller + gripper + safety), the pick job
# runner, the Attach session with graspd, and the executable; the cell file
# in cell/.
find_package(gRPC CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_subdirectory(cell)

graspd_library(graspd_bridge_app
  SOURCES bridge_arm.cc pick_job_spec.cc pick_job_runner.cc bridge_session.cc graspd_link.cc
  PUBLIC_DEPS graspd_bridge_cell graspd_proto graspd_proto_convert graspd_core_common
              graspd_core_arms graspd_bridge_motion graspd_bridge_grippers graspd_bridge_ur_arm
              gRPC::grpc++)

add_executable(graspd-bridge bridge_main.cc)
target_link_libraries(graspd-bridge PRIVATE graspd_bridge_app graspd_bridge_cell CLI11::CLI11)
graspd_target_warnings(graspd-bridge)

# graspd_client: the C++ client library (channel, deadlines, x-request-id,
# Health, PlanGrasps, UploadScene). graspd_graspctl: graspctl's testable parts
# (argument parsing, request building, JSON, PNG/PLY rendering, load generation).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)

graspd_library(graspd_client
  SOURCES graspd_client.cc health_check.cc robot_client.cc channel_credentials.cc
  PUBLIC_DEPS graspd_proto
  PRIVATE_DEPS graspd_core_common)

graspd_library(graspd_graspctl
  SOURCES
    # The command line: one table of commands (command_table.cc), each in commands/.
    graspctl/args.cc graspctl/commands.cc graspctl/command_table.cc
    graspctl/commands/health_command.cc graspctl/commands/plan_command.cc
    graspctl/commands/upload_command.cc graspctl/commands/delete_scene_command.cc
    graspctl/commands/make_scene_command.cc
    graspctl/commands/bench_command.cc graspctl/commands/demo_command.cc
    graspctl/commands/eval_cornell_command.cc graspctl/commands/capture_command.cc
    graspctl/commands/batch_command.cc graspctl/commands/pick_command.cc
    graspctl/commands/robots_command.cc graspctl/commands/estop_command.cc
    # Shared by the commands.
    graspctl/connection_args.cc graspctl/plan_options.cc graspctl/number_list.cc
    graspctl/plan_request.cc graspctl/rgbd_files.cc graspctl/response_json.cc
    graspctl/json_line.cc graspctl/progress_bar.cc
    graspctl/render_png.cc graspctl/top_view.cc graspctl/render_ply.cc
    # bench: load generation and its report.
    graspctl/bench.cc graspctl/bench_report.cc graspctl/load_mix.cc graspctl/load_stats.cc
    graspctl/load_memory_sampler.cc
    # demo, capture and batch inputs and outputs.
    graspctl/demo_setup.cc graspctl/demo_inputs.cc graspctl/demo_frames.cc
    graspctl/demo_requests.cc graspctl/demo_outputs.cc
    graspctl/capture_inputs.cc graspctl/capture_output.cc
    graspctl/batch_manifest.cc graspctl/batch_shard.cc graspctl/batch_results.cc
  PUBLIC_DEPS graspd_client graspd_proto graspd_proto_convert graspd_core_cloud graspd_core_io graspd_core_scene graspd_core_common
              graspd_core_mesh graspd_core_mocap graspd_core_markers graspd_core_generative opencv_core
              graspd_core_capture_files
              Eigen3::Eigen
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs opencv_videoio CLI11::CLI11
               nlohmann_json::nlohmann_json Threads::Threads yaml-cpp)
target_include_directories(graspd_graspctl SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

add_executable(graspctl graspctl/main.cc)
target_link_libraries(graspctl PRIVATE graspd_graspctl)
graspd_target_warnings(graspctl)

# graspd-health-probe: the container health check (exit 0 = SERVING).
add_subdirectory(health_probe)

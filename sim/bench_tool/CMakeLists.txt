# graspd-sim-bench: the physics benchmark as a client of graspd (graspd_client), never of server/.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
graspd_library(graspd_sim_bench
  SOURCES service_planner.cc bench_options.cc bench_report.cc attempt_image.cc
  PUBLIC_DEPS graspd_core_grasp graspd_core_common graspd_sim_protocol graspd_client graspd_proto_convert graspd_core_io nlohmann_json::nlohmann_json
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(graspd_sim_bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

add_executable(graspd-sim-bench main.cc)
target_compile_definitions(graspd-sim-bench PRIVATE
  GRASPD_DEFAULT_DATA_DIR="${GRASPD_ROOT}/../shared/data")
target_link_libraries(graspd-sim-bench PRIVATE graspd_sim_bench CLI11::CLI11)
graspd_target_warnings(graspd-sim-bench)

#pragma once
// graspd-sim-bench's options (flags), validated before anything runs: a bad value is reported
// naming the flag and nothing is simulated.

#include <string>
#include <vector>

#include "core/common/result.h"
#include "sim/bench_tool/service_planner.h"
#include "sim/protocol/clutter_removal.h"

namespace graspd::sim {

struct BenchOptions {
  std::string server = "127.0.0.1:50051";
  std::string scene = "single";
  int objects = 5;  // pile / packed
  int rounds = 10;
  std::string object_set;        // default: $GRASP_DATA_DIR/meshes/ycb
  std::string planner = "auto";  // auto | box | antipodal | generative
  std::string input;             // cloud | rgbd; default rgbd for generative, else cloud
  std::string gripper = "onrobot_rg2";
  std::uint64_t seed = 1;
  std::string out_dir;  // attempts.jsonl, summary.json, one PNG per attempt
  bool json = false;    // JSON lines and the summary on stdout
  double friction = 0.5;
  bool urdf_friction = false;
  bool ideal_sensor = false;
  int render_threads = 2;
  // The round's camera on the hemisphere above the table centre (sim/protocol/scene_generator.h).
  std::vector<double> camera_distance_m{0.5, 0.8};  // min, max
  std::vector<double> camera_polar_deg{0.0, 45.0};  // min, max, from the table's normal
};

// The gripper graspd plans with and the simulated hand uses, by name: onrobot_rg2 (default),
// onrobot_rg6, robotiq_2f85, robotiq_2f140 (strokes and force limits as published; finger sizes
// approximate). INVALID_ARGUMENT naming "--gripper" otherwise.
Result<Gripper> GripperByName(const std::string& name);

// Everything a run needs, from the options; errors name the flag.
struct BenchPlan {
  RoundConfig round;
  ServicePlannerConfig service;
};
Result<BenchPlan> PlanBench(const BenchOptions& options);

// The seed of round `index`: distinct per round, the same for the same (seed, index).
std::uint64_t RoundSeed(std::uint64_t seed, int index);

}  // namespace graspd::sim

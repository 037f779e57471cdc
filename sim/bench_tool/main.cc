// graspd-sim-bench: the physics benchmark through graspd's API (issue 17). Per attempt it renders
// the scene, sends the frame to PlanGrasps as a client would, executes the top-ranked grasp in
// Bullet and reports the outcome; see sim/protocol/clutter_removal.h for the protocol and
// bench/RESULTS.md "Physics benchmark" for the figures and the commands that measure them.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "sim/bench_tool/attempt_image.h"
#include "sim/bench_tool/bench_options.h"
#include "sim/bench_tool/bench_report.h"

namespace {

std::string DefaultObjectSet() {
  const char* data = std::getenv("GRASP_DATA_DIR");
  return (std::filesystem::path(data != nullptr ? data : GRASPD_DEFAULT_DATA_DIR) / "meshes" /
          "ycb")
      .string();
}

int Fail(const std::string& message) {
  std::cerr << "graspd-sim-bench: " << message << "\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace graspd::sim;
  BenchOptions o;
  CLI::App app{
      "graspd-sim-bench: grasp success measured in Bullet, planned through graspd's PlanGrasps"};
  app.add_option("--server", o.server, "graspd address")->capture_default_str();
  app.add_option("--scene", o.scene, "single | pile | packed")->capture_default_str();
  app.add_option("--objects", o.objects, "objects per pile / packed scene")->capture_default_str();
  app.add_option("--rounds", o.rounds, "scenes (rounds of clutter removal)")->capture_default_str();
  app.add_option("--object-set", o.object_set,
                 "folder of object folders (default $GRASP_DATA_DIR/meshes/ycb)");
  app.add_option("--planner", o.planner, "auto | box | antipodal | generative")
      ->capture_default_str();
  app.add_option("--input", o.input, "cloud | rgbd (default: rgbd for generative, else cloud)");
  app.add_option("--gripper", o.gripper, "onrobot_rg2 | onrobot_rg6 | robotiq_2f85 | robotiq_2f140")
      ->capture_default_str();
  app.add_option("--seed", o.seed, "seed of the whole run")->capture_default_str();
  app.add_option("--out", o.out_dir,
                 "write attempts.jsonl, summary.json and a PNG per attempt here");
  app.add_flag("--json", o.json, "JSON lines per attempt and the summary on stdout");
  app.add_option("--friction", o.friction, "one friction coefficient for every contact")
      ->capture_default_str();
  app.add_flag("--urdf-friction", o.urdf_friction,
               "use each object's URDF lateral friction instead");
  app.add_flag("--ideal-sensor", o.ideal_sensor, "exact depth, no noise or dropouts (debugging)");
  app.add_option("--render-threads", o.render_threads, "threads of the ray caster")
      ->capture_default_str();
  app.add_option("--camera-distance-m", o.camera_distance_m,
                 "min,max distance of the camera from the table centre")
      ->delimiter(',')
      ->expected(2)
      ->capture_default_str();
  app.add_option("--camera-polar-deg", o.camera_polar_deg,
                 "min,max angle of the camera from the table's normal")
      ->delimiter(',')
      ->expected(2)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  auto plan = PlanBench(o);
  if (!plan) return Fail(plan.error().ToString());
  const std::string set_dir = o.object_set.empty() ? DefaultObjectSet() : o.object_set;
  auto objects = LoadObjectSet(set_dir);
  if (!objects) return Fail(objects.error().ToString());
  std::ofstream attempts_file;
  if (!o.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    attempts_file.open(std::filesystem::path(o.out_dir) / "attempts.jsonl");
    if (ec || !attempts_file) return Fail("--out: cannot write to " + o.out_dir);
  }

  graspd::client::ClientOptions client_options;
  client_options.address = o.server;
  graspd::client::GraspdClient client(client_options);
  graspd::client::ServingStatus serving = graspd::client::ServingStatus::kUnknown;
  graspd::client::CallOptions health_call;
  health_call.deadline = std::chrono::milliseconds(10'000);
  const grpc::Status health = client.Health(&serving, health_call);
  if (!health.ok() || serving != graspd::client::ServingStatus::kServing) {
    return Fail("--server " + o.server +
                " is not serving: " + graspd::client::FormatStatus(health));
  }
  const GraspPlannerFn planner = MakeServicePlanner(client, plan.value().service);

  BenchIdentity id{o.scene,
                   o.planner,
                   plan.value().service.input == BenchInput::kCloud ? "cloud" : "rgbd",
                   set_dir,
                   o.gripper,
                   o.seed,
                   plan.value().round.scene.object_count,
                   o.friction,
                   o.urdf_friction,
                   o.ideal_sensor};
  BenchSummary summary(id);
  const bool terminal = isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  int planner_errors = 0;
  for (int r = 0; r < o.rounds; ++r) {
    const auto observer = [&](const RoundResult& round, const AttemptRecord& record,
                              const RenderedFrame& frame) {
      const nlohmann::json line = AttemptJson(id, round, r, record);
      if (attempts_file.is_open()) attempts_file << line.dump() << "\n";
      if (o.json) std::cout << line.dump() << "\n" << std::flush;
      if (!o.out_dir.empty()) {
        const std::string png =
            (std::filesystem::path(o.out_dir) /
             ("round" + std::to_string(r) + "_attempt" + std::to_string(record.attempt) + ".png"))
                .string();
        WriteAttemptImage(png, frame, plan.value().round.camera, round.X_WC, record,
                          plan.value().round.hand.gripper.finger_width_m);
      }
      if (terminal) {
        std::fprintf(stderr, "\r[%-30s] round %d/%d, attempt %d ",
                     std::string(30 * (r + 1) / o.rounds, '#').c_str(), r + 1, o.rounds,
                     record.attempt + 1);
      }
    };
    const RoundResult round = RunClutterRemovalRound(plan.value().round, objects.value(),
                                                     RoundSeed(o.seed, r), planner, observer);
    if (round.end_reason == "planner error") ++planner_errors;
    summary.AddRound(round);
  }
  if (terminal) std::fprintf(stderr, "\n");
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::json summary_json = summary.ToJson(wall_s);
  if (!o.out_dir.empty())
    std::ofstream(std::filesystem::path(o.out_dir) / "summary.json")
        << summary_json.dump(2) << "\n";
  if (o.json) {
    std::cout << summary_json.dump() << "\n";
  } else {
    std::cout << summary.ToText(wall_s);
  }
  // Every round ending on a failed call means the service, not the planner, was measured.
  return planner_errors == o.rounds ? 1 : 0;
}

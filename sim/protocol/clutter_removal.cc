#include "sim/protocol/clutter_removal.h"

#include <algorithm>
#include <chrono>
#include <map>

namespace graspd::sim {
namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

}  // namespace

MaybeError ValidateRoundConfig(const RoundConfig& c) {
  if (auto e = ValidatePhysicsConfig(c.physics)) return e;
  if (auto e = ValidateHandConfig(c.hand)) return e;
  if (auto e = ValidateCameraSampling(c.camera_sampling)) return e;
  if (auto e = ValidateSensorNoise(c.noise)) return e;
  if (c.scene.object_count < 1 || c.scene.object_count > 50) {
    return InvalidArgument("objects", "must be in [1, 50]");
  }
  if (c.max_consecutive_failures < 1)
    return InvalidArgument("max_consecutive_failures", "must be >= 1");
  if (c.render_threads < 1) return InvalidArgument("render_threads", "must be >= 1");
  return std::nullopt;
}

RenderMesh TableRenderMesh(double half_extent_m) {
  RenderMesh table;
  const float h = static_cast<float>(half_extent_m);
  table.mesh.vertices = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  table.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  table.flat_rgb = Eigen::Vector3f(0.62f, 0.52f, 0.40f);  // a wooden top
  return table;
}

RoundResult RunClutterRemovalRound(const RoundConfig& config,
                                   const std::vector<ObjectModel>& objects, std::uint64_t seed,
                                   const GraspPlannerFn& planner, const AttemptObserver& observer) {
  GRASPD_CHECK_MSG(!ValidateRoundConfig(config), "RoundConfig not validated");
  const auto scene_start = Clock::now();
  RoundResult round;
  round.seed = seed;
  std::mt19937_64 rng(seed);
  PhysicsWorld world(config.physics);
  const PlacedScene scene = GenerateScene(world, objects, config.scene, rng);
  round.X_WC = SampleCameraPose(config.camera_sampling, rng);
  round.scene_wall_s = MsSince(scene_start) / 1000;

  DepthRenderer renderer;
  renderer.AddBody(TableRenderMesh(config.physics.table_half_extent_m));
  std::map<int, int> body_of_handle;
  for (int handle : scene.handles) {
    round.placed.push_back(world.Model(handle).name);
    body_of_handle[handle] = renderer.AddBody(world.Model(handle).visual);
  }
  const int max_attempts = config.max_attempts > 0 ? config.max_attempts
                                                   : static_cast<int>(scene.handles.size()) *
                                                         (config.max_consecutive_failures + 1);
  int consecutive_failures = 0;
  for (int attempt = 0;; ++attempt) {
    if (world.ObjectHandles().empty()) {
      round.end_reason = "table empty";
      break;
    }
    if (consecutive_failures >= config.max_consecutive_failures) {
      round.end_reason = std::to_string(config.max_consecutive_failures) + " failures in a row";
      break;
    }
    if (attempt >= max_attempts) {
      round.end_reason = "attempt limit";
      break;
    }
    AttemptRecord record;
    record.attempt = attempt;
    const std::vector<int> on_table = world.ObjectHandles();
    record.objects_on_table = static_cast<int>(on_table.size());
    for (auto& [handle, body] : body_of_handle) {
      const bool present = std::ranges::count(on_table, handle) > 0;
      renderer.SetVisible(body, present);
      if (present) renderer.SetPose(body, world.ObjectPose(handle));
    }
    const auto render_start = Clock::now();
    const RenderedFrame frame = renderer.Render(
        config.camera, round.X_WC, config.noise,
        seed * 1000003u + static_cast<std::uint64_t>(attempt), config.render_threads);
    record.render_ms = MsSince(render_start);
    record.answer = planner(PlannerInput{&frame, config.camera, round.X_WC});
    if (!record.answer.has_grasp) {
      round.end_reason = record.answer.error ? "planner error" : "no grasp";
      round.records.push_back(record);
      if (observer) observer(round, round.records.back(), frame);
      break;
    }
    const auto physics_start = Clock::now();
    GraspExecution execution =
        ExecuteGrasp(world, config.hand, record.answer.X_WG, record.answer.opening_m,
                     record.answer.approach, config.protocol);
    const int named =
        execution.held_object >= 0 ? execution.held_object : execution.intended_object;
    if (named >= 0) record.object = world.Model(named).name;
    ++round.attempts;
    if (execution.outcome == GraspOutcome::kSuccess) {
      ++round.successes;
      ++round.removed;
      consecutive_failures = 0;
      world.RemoveObject(execution.held_object);
    } else {
      ++consecutive_failures;
    }
    // The hand is gone; whatever it disturbed settles before the next frame.
    world.Settle(2.0);
    record.physics_wall_s = MsSince(physics_start) / 1000;
    record.execution = execution;
    round.records.push_back(record);
    if (observer) observer(round, round.records.back(), frame);
  }
  return round;
}

}  // namespace graspd::sim

#pragma once
// One round of the clutter-removal protocol (VGN, GIGA): a seeded scene is placed and settled;
// then, until the table is empty, the planner returns no grasp, or `max_consecutive_failures`
// attempts in a row fail: render the scene from the round's camera, ask the planner for a grasp,
// execute the top-ranked one (sim/protocol/grasp_execution.h), remove a lifted object, let the
// rest settle. Grasp success rate = successes / attempts; declutter rate = removed / placed.
// The planner is a callback, so the same round runs through graspd's API (graspd-sim-bench) or
// with hand-made grasps (tests). Deterministic for a seed and a deterministic planner.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/physics/parallel_jaw_hand.h"
#include "sim/protocol/grasp_execution.h"
#include "sim/protocol/scene_generator.h"
#include "sim/render/depth_renderer.h"
#include "sim/render/sensor_noise.h"

namespace graspd::sim {

// What the planner sees: one frame from the round's camera.
struct PlannerInput {
  const RenderedFrame* frame = nullptr;
  PinholeCamera camera;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
};

// The planner's answer: the top-ranked grasp in the world frame, or none with its reason.
struct PlannerAnswer {
  bool has_grasp = false;
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  double opening_m = 0.0;
  double score = 0.0;
  ApproachKind approach = ApproachKind::kTop;
  std::string reason;  // why no grasp (the service's words), or an error's message
  bool error = false;  // the call failed (not "no grasp"): the round stops and says so
  double plan_ms = 0.0;
};
using GraspPlannerFn = std::function<PlannerAnswer(const PlannerInput&)>;

struct RoundConfig {
  SceneConfig scene;
  PhysicsConfig physics;
  HandConfig hand;
  ExecutionProtocol protocol;
  CameraSampling camera_sampling;
  PinholeCamera camera;
  SensorNoiseModel noise;
  int max_consecutive_failures = 2;
  // A safety net only: 0 means 3 per placed object, more than the failure rule ever allows.
  int max_attempts = 0;
  int render_threads = 2;
};

MaybeError ValidateRoundConfig(const RoundConfig& config);

struct AttemptRecord {
  int attempt = 0;  // 0-based within the round
  PlannerAnswer answer;
  std::optional<GraspExecution> execution;  // absent when the planner gave no grasp
  std::string object;  // the held object's name, else the intended one's, else ""
  double render_ms = 0.0;
  double physics_wall_s = 0.0;  // wall time of the execution and the settling after it
  int objects_on_table = 0;     // before the attempt
};

struct RoundResult {
  std::uint64_t seed = 0;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  std::vector<std::string> placed;  // object names after settling
  int removed = 0, attempts = 0, successes = 0;
  std::string end_reason;  // "table empty", "no grasp", "2 failures in a row", "attempt limit",
                           // "planner error"
  std::vector<AttemptRecord> records;
  double scene_wall_s = 0.0;
};

// Called after each attempt (for progress and per-attempt output); may be empty.
using AttemptObserver =
    std::function<void(const RoundResult&, const AttemptRecord&, const RenderedFrame&)>;

RoundResult RunClutterRemovalRound(const RoundConfig& config,
                                   const std::vector<ObjectModel>& objects, std::uint64_t seed,
                                   const GraspPlannerFn& planner,
                                   const AttemptObserver& observer = {});

// The renderer's mesh for the table top (the plane z_W = 0 over the physics table).
RenderMesh TableRenderMesh(double half_extent_m);

}  // namespace graspd::sim

#include "sim/bench_tool/bench_options.h"

#include <cmath>

namespace graspd::sim {

Result<Gripper> GripperByName(const std::string& name) {
  Gripper g;  // the OnRobot RG2 (core/grasp/gripper.h)
  g.name = name;
  if (name == "onrobot_rg2") return g;
  if (name == "onrobot_rg6") {
    g.max_opening_m = 0.160;
    g.finger_depth_m = 0.05;
    g.finger_width_m = 0.025;
    g.max_force_n = 120.0;
    return g;
  }
  if (name == "robotiq_2f85") {
    g.max_opening_m = 0.085;
    g.finger_depth_m = 0.038;
    g.finger_width_m = 0.022;
    g.finger_thickness_m = 0.008;
    g.max_force_n = 235.0;
    return g;
  }
  if (name == "robotiq_2f140") {
    g.max_opening_m = 0.140;
    g.finger_depth_m = 0.055;
    g.finger_width_m = 0.027;
    g.max_force_n = 125.0;
    return g;
  }
  return InvalidArgument("--gripper",
                         "unknown gripper \"" + name +
                             "\" (known: onrobot_rg2, onrobot_rg6, robotiq_2f85, robotiq_2f140)");
}

std::uint64_t RoundSeed(std::uint64_t seed, int index) {
  std::uint64_t z =
      seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(index) + 1;  // splitmix64
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

Result<BenchPlan> PlanBench(const BenchOptions& o) {
  BenchPlan plan;
  auto scene = ParseSceneKind(o.scene);
  if (!scene) return InvalidArgument("--scene", scene.error().message);
  plan.round.scene.kind = scene.value();
  plan.round.scene.object_count = scene.value() == SceneKind::kSingle ? 1 : o.objects;
  if (o.objects < 1 || o.objects > 20) return InvalidArgument("--objects", "must be in [1, 20]");
  if (o.rounds < 1) return InvalidArgument("--rounds", "must be >= 1");
  if (o.render_threads < 1 || o.render_threads > 64)
    return InvalidArgument("--render-threads", "must be in [1, 64]");
  if (!std::isfinite(o.friction) || o.friction <= 0 || o.friction > 2) {
    return InvalidArgument("--friction", "must be in (0, 2]");
  }
  if (o.planner == "auto") {
    plan.service.planner = graspd::v1::PLANNER_AUTO;
  } else if (o.planner == "box") {
    plan.service.planner = graspd::v1::PLANNER_BOX;
  } else if (o.planner == "antipodal") {
    plan.service.planner = graspd::v1::PLANNER_ANTIPODAL;
  } else if (o.planner == "generative") {
    plan.service.planner = graspd::v1::PLANNER_GENERATIVE;
  } else {
    return InvalidArgument(
        "--planner", "must be auto, box, antipodal or generative (got \"" + o.planner + "\")");
  }
  const std::string input =
      o.input.empty() ? (o.planner == "generative" ? "rgbd" : "cloud") : o.input;
  if (input == "cloud") {
    plan.service.input = BenchInput::kCloud;
  } else if (input == "rgbd") {
    plan.service.input = BenchInput::kRgbd;
  } else {
    return InvalidArgument("--input", "must be cloud or rgbd (got \"" + input + "\")");
  }
  if (o.planner == "generative" && plan.service.input == BenchInput::kCloud) {
    return InvalidArgument("--input",
                           "the generative planner plans on depth images: use --input rgbd");
  }
  auto gripper = GripperByName(o.gripper);
  if (!gripper) return gripper.error();
  plan.service.gripper = gripper.value();
  plan.round.hand.gripper = gripper.value();
  plan.round.physics.friction = o.friction;
  plan.round.physics.use_urdf_friction = o.urdf_friction;
  plan.round.noise.ideal = o.ideal_sensor;
  plan.round.render_threads = o.render_threads;
  if (o.camera_distance_m.size() != 2 || o.camera_polar_deg.size() != 2) {
    return InvalidArgument(
        o.camera_distance_m.size() != 2 ? "--camera-distance-m" : "--camera-polar-deg",
        "needs two values: min,max");
  }
  plan.round.camera_sampling = {o.camera_distance_m[0], o.camera_distance_m[1],
                                o.camera_polar_deg[0], o.camera_polar_deg[1]};
  if (auto e = ValidateCameraSampling(plan.round.camera_sampling)) {
    return InvalidArgument(
        e->field == "camera.distance_m" ? "--camera-distance-m" : "--camera-polar-deg", e->message);
  }
  if (auto e = ValidateRoundConfig(plan.round)) return *e;
  return plan;
}

}  // namespace graspd::sim

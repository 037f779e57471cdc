#include "client/graspctl/plan_options.h"

#include <CLI/CLI.hpp>

#include <algorithm>

#include "client/graspctl/command.h"
#include "client/graspctl/number_list.h"

namespace graspd::graspctl {
namespace {

void AddSceneOptions(CLI::App& cmd, SceneSource& scene) {
  cmd.add_option("--cloud", scene.cloud_path, "PCD or PLY file sent as the scene");
  cmd.add_option("--scene", scene.scene_name, "name of a scene uploaded earlier");
  cmd.add_flag("--example", scene.example, "plan on the built-in synthetic tabletop");
  cmd.add_option("--seed", scene.example_seed, "noise seed of --example")->capture_default_str();
  cmd.add_flag("--packed", scene.packed,
               "send --cloud as a PackedPointCloud (decoded here) instead of the file bytes");
  cmd.add_option("--depth", scene.depth_path,
                 "depth image (16-bit PNG/PGM with --depth-scale, or float TIFF in metres)");
  cmd.add_option("--color", scene.color_path, "colour image registered to --depth (PNG/JPEG)");
  cmd.add_option("--intrinsics", scene.intrinsics_path,
                 "JSON {\"fx\",\"fy\",\"cx\",\"cy\",\"width\",\"height\"} of --depth");
  cmd.add_option("--depth-scale", scene.depth_scale_m, "metres per unit of 16-bit depth")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

std::string CheckSceneSource(const PlanArgs& plan) {
  const SceneSource& s = plan.scene;
  const int sources = (s.cloud_path.empty() ? 0 : 1) + (s.scene_name.empty() ? 0 : 1) +
                      (s.example ? 1 : 0) + (s.depth_path.empty() ? 0 : 1);
  if (sources != 1) {
    return UsageError("exactly one of --cloud, --scene, --example, --depth is required");
  }
  if (s.packed && s.cloud_path.empty()) return UsageError("--packed: needs --cloud");
  if (!s.depth_path.empty() && s.intrinsics_path.empty()) {
    return UsageError("--depth: needs --intrinsics");
  }
  if (s.depth_path.empty() && (!s.color_path.empty() || !s.intrinsics_path.empty())) {
    return UsageError("--color/--intrinsics: need --depth");
  }
  if (!plan.target.empty() && s.color_path.empty()) {
    return UsageError("--target: needs --depth and --color (the detector looks at the colour)");
  }
  if (plan.planner == "generative" && s.depth_path.empty()) {
    return UsageError("--planner generative: needs --depth");
  }
  return "";
}

}  // namespace

void AddPlanOptions(CLI::App& cmd, PlanArgs& plan, PlanOptionText& text) {
  AddSceneOptions(cmd, plan.scene);
  cmd.add_option("--planner", plan.planner, "box | auto | antipodal | generative")
      ->check(CLI::IsMember({"box", "auto", "antipodal", "generative"}))
      ->capture_default_str();
  cmd.add_option("--target", plan.target,
                 "plan for the most confident detection of this class (e.g. bottle); needs "
                 "--depth and --color and a server with a detector");
  cmd.add_option("--roi", text.roi,
                 "workspace box xmin,ymin,zmin,xmax,ymax,zmax in the cloud frame (m)");
  cmd.add_option("--gripper", text.gripper,
                 "max_opening_m[,finger_depth_m,finger_width_m,finger_thickness_m,"
                 "opening_margin_m,max_force_n]; omitted or 0 = the server's default");
  cmd.add_option("--gravity", text.gravity, "gravity direction x,y,z in the cloud frame");
  cmd.add_option("--max-grasps", plan.max_grasps, "0 = server default")->capture_default_str();
  cmd.add_option("--deadline-ms", plan.deadline_ms, "per call")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_option("--request-id", plan.request_id, "sent as x-request-id");
}

std::string FinishPlanOptions(PlanArgs& plan, const PlanOptionText& text) {
  if (std::string problem = CheckSceneSource(plan); !problem.empty()) return problem;
  std::string why;
  if (!text.roi.empty()) {
    auto v = ParseNumberList(text.roi, 6, 6, &why);
    if (!v) return UsageError("--roi: " + why);
    for (int i = 0; i < 3; ++i) {
      if ((*v)[i] > (*v)[i + 3]) return UsageError("--roi: min must not exceed max");
    }
    plan.roi.emplace();
    std::copy(v->begin(), v->end(), plan.roi->begin());
  }
  if (!text.gripper.empty()) {
    auto v = ParseNumberList(text.gripper, 1, 6, &why);
    if (!v) return UsageError("--gripper: " + why);
    for (double x : *v) {
      if (x < 0) return UsageError("--gripper: values must be >= 0");
    }
    plan.gripper = *v;
  }
  if (!text.gravity.empty()) {
    auto v = ParseNumberList(text.gravity, 3, 3, &why);
    if (!v) return UsageError("--gravity: " + why);
    plan.gravity = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
    if (plan.gravity->norm() < 1e-9) return UsageError("--gravity: must not be the zero vector");
  }
  return "";
}

}  // namespace graspd::graspctl

#pragma once
// The scene and planning options that plan, bench and pick share (and that a
// batch manifest's scenes carry): where the scene comes from and what the
// planner is asked for. AddPlanOptions binds the flags; the comma lists are
// parsed afterwards by FinishPlanOptions, which also checks the scene source.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace CLI {
class App;
}  // namespace CLI

namespace graspd::graspctl {

// Where the scene of a plan or bench comes from: exactly one is set.
struct SceneSource {
  std::string cloud_path;  // PCD/PLY file
  std::string scene_name;  // uploaded earlier
  bool example = false;    // the built-in synthetic tabletop
  std::uint64_t example_seed = 7;
  bool packed = false;  // send --cloud as a PackedPointCloud instead of file bytes
  // An RGB-D frame (client/graspctl/rgbd_files.h): depth image, optional
  // registered colour, intrinsics JSON {"fx","fy","cx","cy","width","height"}.
  std::string depth_path;
  std::string color_path;
  std::string intrinsics_path;
  double depth_scale_m = 0.001;  // metres per unit of 16-bit depth
};

struct PlanArgs {
  SceneSource scene;
  std::string planner =
      "auto";          // auto (box, or pipeline B with a target) | box | antipodal | generative
  std::string target;  // a detector class (needs an RGB-D scene)
  std::optional<std::array<double, 6>> roi;  // xmin,ymin,zmin,xmax,ymax,zmax (m)
  // max_opening_m[,finger_depth_m,finger_width_m,finger_thickness_m,opening_margin_m,max_force_n]
  std::vector<double> gripper;
  std::optional<Eigen::Vector3d> gravity;
  std::uint32_t max_grasps = 0;  // 0 = server default
  int deadline_ms = 30'000;
  bool json = false;     // plan and pick only (their own --json)
  std::string png_path;  // plan only
  std::string ply_path;  // plan only
  std::string request_id;
};

// --roi, --gripper, --gravity as typed.
struct PlanOptionText {
  std::string roi, gripper, gravity;
};

// The scene flags (--cloud, --scene, --example, --depth ...) and the planning
// flags (--planner, --target, --roi, --gripper, --gravity, --max-grasps,
// --deadline-ms, --request-id).
void AddPlanOptions(CLI::App& cmd, PlanArgs& plan, PlanOptionText& text);

// Parses the comma lists into `plan` and checks the scene source: "" when all
// is well, else a usage error naming the flag.
std::string FinishPlanOptions(PlanArgs& plan, const PlanOptionText& text);

}  // namespace graspd::graspctl

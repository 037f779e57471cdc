#include "server/plan_request_conversion.h"

#include <cmath>
#include <sstream>

namespace graspd::server {
namespace {

std::string Number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

MaybeError CheckFinite(const v1::Vector3& v, const std::string& field) {
  for (auto [value, axis] : {std::pair{v.x(), "x"}, {v.y(), "y"}, {v.z(), "z"}}) {
    if (!std::isfinite(value)) {
      return InvalidArgument(field + "." + axis, "must be finite (got " + Number(value) + ")");
    }
  }
  return std::nullopt;
}

Eigen::Vector3d ToEigen(const v1::Vector3& v) { return {v.x(), v.y(), v.z()}; }

// 0 = default; negative or non-finite is an error.
MaybeError Override(double requested, double& target, const std::string& field) {
  if (!std::isfinite(requested) || requested < 0) {
    return InvalidArgument(
        field, "must be positive, or 0 for the server default (got " + Number(requested) + ")");
  }
  if (requested > 0) target = requested;
  return std::nullopt;
}

Result<v1::Planner> ResolvePlanner(int value) {
  if (!v1::Planner_IsValid(value)) {
    return InvalidArgument("planner", "unknown value " + std::to_string(value));
  }
  const auto planner = static_cast<v1::Planner>(value);
  switch (planner) {
    case v1::PLANNER_UNSPECIFIED:
    case v1::PLANNER_AUTO:
    case v1::PLANNER_BOX:
      return v1::PLANNER_BOX;
    default:
      return Error{ErrorCode::kUnimplemented, "planner",
                   v1::Planner_Name(planner) + " is not available in this build (use PLANNER_BOX)"};
  }
}

MaybeError ConvertWorkspace(const v1::AxisAlignedBox& box, PlanSettings& out) {
  if (auto e = CheckFinite(box.min_m(), "workspace.min_m")) return e;
  if (auto e = CheckFinite(box.max_m(), "workspace.max_m")) return e;
  AxisAlignedBox workspace{ToEigen(box.min_m()), ToEigen(box.max_m())};
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (workspace.min_m[i] > workspace.max_m[i]) {
      return InvalidArgument(std::string("workspace.min_m.") + axes[i],
                             "greater than max_m." + std::string(axes[i]) + " (" +
                                 Number(workspace.min_m[i]) + " > " + Number(workspace.max_m[i]) +
                                 ")");
    }
  }
  out.request.workspace = workspace;
  out.workspace_frame_id = box.frame_id();
  return std::nullopt;
}

MaybeError ConvertTarget(const v1::Target& target, TabletopRequest& out) {
  switch (target.kind_case()) {
    case v1::Target::kClassName:
      return Error{ErrorCode::kFailedPrecondition, "target.class_name",
                   "no detector configured (targets by class name are not available yet)"};
    case v1::Target::kObjectId:
      out.target_object_id = target.object_id();
      return std::nullopt;
    case v1::Target::kImageBox: {
      const v1::ImageBox& b = target.image_box();
      if (b.width_px() <= 0 || b.height_px() <= 0) {
        return InvalidArgument(
            b.width_px() <= 0 ? "target.image_box.width_px" : "target.image_box.height_px",
            "must be positive");
      }
      out.target_image_box = ImageBox{b.x_px(), b.y_px(), b.width_px(), b.height_px()};
      return std::nullopt;
    }
    case v1::Target::KIND_NOT_SET:
      return std::nullopt;
  }
  return std::nullopt;
}

MaybeError ApplySegmentation(const v1::SegmentationOptions& s, TabletopPlannerConfig& config) {
  if (auto e = Override(s.voxel_size_m(), config.voxel_size_m, "segmentation.voxel_size_m")) {
    return e;
  }
  if (auto e = Override(s.plane_distance_m(), config.plane_distance_m,
                        "segmentation.plane_distance_m")) {
    return e;
  }
  if (auto e = Override(s.cluster_tolerance_m(), config.cluster_tolerance_m,
                        "segmentation.cluster_tolerance_m")) {
    return e;
  }
  if (auto e = Override(s.box_margin_m(), config.box_margin_m, "segmentation.box_margin_m")) {
    return e;
  }
  if (s.min_cluster_points() > 0) {
    config.min_cluster_points = static_cast<int>(std::min<std::uint32_t>(
        s.min_cluster_points(), static_cast<std::uint32_t>(config.max_cluster_points)));
  }
  if (auto e = ValidateTabletopConfig(config)) {
    e->field = "segmentation." + e->field;
    return e;
  }
  return std::nullopt;
}

}  // namespace

Result<Gripper> ConvertGripper(const v1::Gripper& in, const Gripper& defaults) {
  Gripper g = defaults;
  if (!in.name().empty()) g.name = in.name();
  const std::pair<double, double*> members[] = {{in.max_opening_m(), &g.max_opening_m},
                                                {in.min_opening_m(), &g.min_opening_m},
                                                {in.finger_depth_m(), &g.finger_depth_m},
                                                {in.finger_width_m(), &g.finger_width_m},
                                                {in.finger_thickness_m(), &g.finger_thickness_m},
                                                {in.opening_margin_m(), &g.opening_margin_m},
                                                {in.max_force_n(), &g.max_force_n}};
  const char* names[] = {"max_opening_m",  "min_opening_m",      "finger_depth_m",
                         "finger_width_m", "finger_thickness_m", "opening_margin_m",
                         "max_force_n"};
  for (std::size_t i = 0; i < std::size(members); ++i) {
    if (auto e =
            Override(members[i].first, *members[i].second, std::string("gripper.") + names[i])) {
      return *e;
    }
  }
  if (auto e = ValidateGripper(g, "gripper")) return *e;
  return g;
}

Result<PlanSettings> ConvertPlanSettings(const v1::PlanGraspsRequest& request,
                                         const ServerConfig& config) {
  PlanSettings out;
  if (request.scene_case() == v1::PlanGraspsRequest::SCENE_NOT_SET) {
    return InvalidArgument("scene", "one of cloud, cloud_file, rgbd, scene_name is required");
  }
  Result<v1::Planner> planner = ResolvePlanner(request.planner());
  if (!planner.ok()) return planner.error();
  out.planner = *planner;

  Result<Gripper> gripper = ConvertGripper(request.gripper(), config.default_gripper);
  if (!gripper.ok()) return gripper.error();
  out.request.gripper = std::move(gripper).value();

  if (request.has_workspace()) {
    if (auto e = ConvertWorkspace(request.workspace(), out)) return *e;
  }
  if (request.has_gravity()) {
    if (auto e = CheckFinite(request.gravity(), "gravity")) return *e;
    const Eigen::Vector3d g = ToEigen(request.gravity());
    if (g.norm() > 0) out.request.gravity_F = g.normalized();  // zero = unknown
  }
  if (request.has_sensor_origin()) {
    if (auto e = CheckFinite(request.sensor_origin(), "sensor_origin")) return *e;
    out.request.sensor_origin_F = ToEigen(request.sensor_origin());
  }
  if (auto e = ConvertTarget(request.target(), out.request)) return *e;

  const std::uint32_t max_grasps = request.limits().max_grasps();
  const std::uint32_t max_objects = request.limits().max_objects();
  out.request.max_grasps = max_grasps > 0 ? max_grasps : config.default_max_grasps;
  out.request.max_objects = max_objects > 0 ? max_objects : config.default_max_objects;

  out.planner_config = config.planner;
  if (auto e = ApplySegmentation(request.segmentation(), out.planner_config)) return *e;
  return out;
}

MaybeError CheckWorkspaceFrame(const PlanSettings& settings, const std::string& scene_frame_id) {
  if (settings.workspace_frame_id.empty() || settings.workspace_frame_id == scene_frame_id) {
    return std::nullopt;
  }
  return InvalidArgument("workspace.frame_id", "'" + settings.workspace_frame_id +
                                                   "' differs from the scene's frame '" +
                                                   scene_frame_id + "'");
}

}  // namespace graspd::server

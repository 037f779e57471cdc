#include "server/conversion/plan_request_conversion.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "proto/convert/pose_conversion.h"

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

// PLANNER_MULTI_VIEW plans on one cloud fused from several views: not on one
// RGB-D frame, and on the one object standing on the ground (no target).
MaybeError CheckMultiViewRoute(const v1::PlanGraspsRequest& request) {
  if (request.scene_case() == v1::PlanGraspsRequest::kRgbd) {
    return InvalidArgument("rgbd",
                           "one RGB-D frame is a single view; PLANNER_MULTI_VIEW plans on a cloud "
                           "fused from several views (cloud, cloud_file or scene_name) with their "
                           "view_poses");
  }
  if (request.target().kind_case() != v1::Target::KIND_NOT_SET) {
    return InvalidArgument("target",
                           "PLANNER_MULTI_VIEW plans on the one object standing on the ground; "
                           "leave target unset");
  }
  return std::nullopt;
}

// Which pipeline serves the request (see PlanRoute).
MaybeError ResolveRoute(const v1::PlanGraspsRequest& request, PlanSettings& out) {
  const int value = request.planner();
  if (!v1::Planner_IsValid(value)) {
    return InvalidArgument("planner", "unknown value " + std::to_string(value));
  }
  const auto planner = static_cast<v1::Planner>(value);
  const bool rgbd = request.scene_case() == v1::PlanGraspsRequest::kRgbd;
  const bool by_class = request.target().kind_case() == v1::Target::kClassName;
  if (by_class && !rgbd) {
    return InvalidArgument("target.class_name",
                           "a class target needs an rgbd scene (a colour image to detect in)");
  }
  switch (planner) {
    case v1::PLANNER_UNSPECIFIED:
    case v1::PLANNER_AUTO:
      out.route = by_class ? PlanRoute::kDetection : PlanRoute::kAutoCloud;
      break;
    case v1::PLANNER_BOX:
      if (by_class) {
        return InvalidArgument("planner",
                               "PLANNER_BOX cannot aim at a class; use PLANNER_AUTO, "
                               "PLANNER_ANTIPODAL or PLANNER_GENERATIVE");
      }
      out.route = PlanRoute::kBox;
      break;
    case v1::PLANNER_ANTIPODAL:
      out.route = by_class ? PlanRoute::kDetection : PlanRoute::kAntipodalCloud;
      break;
    case v1::PLANNER_GENERATIVE:
      if (!rgbd) {
        return InvalidArgument("planner",
                               "PLANNER_GENERATIVE plans on depth images: send an "
                               "rgbd scene");
      }
      out.route = PlanRoute::kGenerative;
      break;
    case v1::PLANNER_MULTI_VIEW:
      if (auto e = CheckMultiViewRoute(request)) return e;
      out.route = PlanRoute::kMultiView;
      out.planner = v1::PLANNER_MULTI_VIEW;
      return std::nullopt;
    default:
      return Error{ErrorCode::kUnimplemented, "planner",
                   v1::Planner_Name(planner) + " is not available in this build"};
  }
  out.planner = out.route == PlanRoute::kBox          ? v1::PLANNER_BOX
                : out.route == PlanRoute::kAutoCloud  ? v1::PLANNER_AUTO
                : out.route == PlanRoute::kGenerative ? v1::PLANNER_GENERATIVE
                                                      : v1::PLANNER_ANTIPODAL;
  return std::nullopt;
}

// view_poses (X_FC): two or more, not all one view, for PLANNER_MULTI_VIEW; none for the others.
MaybeError ConvertViewPoses(const v1::PlanGraspsRequest& request, PlanSettings& out) {
  const int n = request.view_poses_size();
  if (out.route != PlanRoute::kMultiView) {
    if (n == 0) return std::nullopt;
    std::string why = "only PLANNER_MULTI_VIEW takes view poses (got ";
    why.append(std::to_string(n)).append(")");
    return InvalidArgument("view_poses", why);
  }
  if (n == 0) {
    return InvalidArgument("view_poses",
                           "PLANNER_MULTI_VIEW needs the poses of the views the scene was fused "
                           "from (two or more); got none");
  }
  if (n == 1) {
    return InvalidArgument("view_poses",
                           "one pose is a single view; PLANNER_MULTI_VIEW needs two or more");
  }
  for (int i = 0; i < n; ++i) {
    std::string field = "view_poses[";
    field.append(std::to_string(i)).append("]");
    Result<Pose> X_FC = FromProtoPose(request.view_poses(i), field);
    if (!X_FC.ok()) return X_FC.error();
    out.view_poses.push_back(*X_FC);
  }
  constexpr double kSamePositionM = 1e-3;
  constexpr double kSameAngleRad = std::numbers::pi / 180.0;
  const Pose& first = out.view_poses.front();
  for (const Pose& X_FC : out.view_poses) {
    const double moved_m = (X_FC.translation() - first.translation()).norm();
    const double turned_rad =
        Eigen::AngleAxisd(first.rotation().transpose() * X_FC.rotation()).angle();
    if (moved_m > kSamePositionM || turned_rad > kSameAngleRad) return std::nullopt;
  }
  std::string why = "all ";
  why.append(std::to_string(n)).append(" poses are one view (within 1 mm and 1 degree)");
  return InvalidArgument("view_poses", why);
}

// PLANNER_MULTI_VIEW cleans with pipeline D's thresholds: of the segmentation
// options only plane_distance_m applies (the ground plane's RANSAC band).
MaybeError ApplyMultiViewSegmentation(const v1::SegmentationOptions& s, PlanSettings& out) {
  if (auto e = OverrideUnlessZero(s.plane_distance_m(), out.multi_view_plane_distance_m,
                                  "segmentation.plane_distance_m")) {
    return e;
  }
  const std::pair<bool, const char*> unused[] = {
      {s.voxel_size_m() != 0, "segmentation.voxel_size_m"},
      {s.cluster_tolerance_m() != 0, "segmentation.cluster_tolerance_m"},
      {s.min_cluster_points() != 0, "segmentation.min_cluster_points"},
      {s.box_margin_m() != 0, "segmentation.box_margin_m"}};
  for (const auto& [set, field] : unused) {
    if (set) {
      return InvalidArgument(field,
                             "not used by PLANNER_MULTI_VIEW (of segmentation only "
                             "plane_distance_m applies)");
    }
  }
  return std::nullopt;
}

MaybeError ConvertArms(const google::protobuf::RepeatedPtrField<v1::Arm>& arms,
                       std::vector<ArmDescription>& out) {
  for (int i = 0; i < arms.size(); ++i) {
    const v1::Arm& arm = arms[i];
    const std::string field = "arms[" + std::to_string(i) + "]";
    ArmDescription a;
    a.name = arm.name().empty() ? "arm" + std::to_string(i) : arm.name();
    Result<Pose> base = FromProtoPose(arm.base_pose(), field + ".base_pose");
    if (!base.ok()) return base.error();
    Result<Pose> hand = FromProtoPose(arm.hand_pose(), field + ".hand_pose");
    if (!hand.ok()) return hand.error();
    a.X_WBase = *base;
    a.X_WHand = *hand;
    switch (arm.reach_case()) {
      case v1::Arm::kReachRadiusM:
        if (!(arm.reach_radius_m() > 0) || !std::isfinite(arm.reach_radius_m())) {
          return InvalidArgument(field + ".reach_radius_m", "must be positive and finite");
        }
        a.reachable = WorkspaceSphere(a.X_WBase.translation(), arm.reach_radius_m());
        break;
      case v1::Arm::kReachBox: {
        const v1::AxisAlignedBox& b = arm.reach_box();
        if (auto e = CheckFinite(b.min_m(), field + ".reach_box.min_m")) return e;
        if (auto e = CheckFinite(b.max_m(), field + ".reach_box.max_m")) return e;
        a.reachable = WorkspaceBox(AxisAlignedBox{ToEigen(b.min_m()), ToEigen(b.max_m())});
        break;
      }
      case v1::Arm::REACH_NOT_SET:
        return InvalidArgument(field + ".reach", "reach_radius_m or reach_box is required");
    }
    out.push_back(std::move(a));
  }
  return std::nullopt;
}

MaybeError ConvertMethodOverrides(
    const google::protobuf::RepeatedPtrField<v1::SegmentationMethodOverride>& overrides,
    std::map<std::string, SegmentationMethod>& out) {
  for (int i = 0; i < overrides.size(); ++i) {
    const std::string field = "segmentation_methods[" + std::to_string(i) + "]";
    if (overrides[i].class_name().empty()) {
      return InvalidArgument(field + ".class_name", "required");
    }
    std::optional<SegmentationMethod> method = ParseSegmentationMethod(overrides[i].method());
    if (!method) {
      return InvalidArgument(field + ".method",
                             "unknown method '" + overrides[i].method() +
                                 "' (planar, vertical_planar_handle, horizontal_planar, tabletop, "
                                 "cylinder, sphere, region_growing, none)");
    }
    out[overrides[i].class_name()] = *method;
  }
  return std::nullopt;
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
      if (target.class_name().empty()) return InvalidArgument("target.class_name", "empty");
      return std::nullopt;  // the detection pipeline aims at it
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
  if (auto e =
          OverrideUnlessZero(s.voxel_size_m(), config.voxel_size_m, "segmentation.voxel_size_m")) {
    return e;
  }
  if (auto e = OverrideUnlessZero(s.plane_distance_m(), config.plane_distance_m,
                                  "segmentation.plane_distance_m")) {
    return e;
  }
  if (auto e = OverrideUnlessZero(s.cluster_tolerance_m(), config.cluster_tolerance_m,
                                  "segmentation.cluster_tolerance_m")) {
    return e;
  }
  if (auto e =
          OverrideUnlessZero(s.box_margin_m(), config.box_margin_m, "segmentation.box_margin_m")) {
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

MaybeError OverrideUnlessZero(double requested, double& target, const std::string& field) {
  if (!std::isfinite(requested) || requested < 0) {
    return InvalidArgument(
        field, "must be positive, or 0 for the server default (got " + Number(requested) + ")");
  }
  if (requested > 0) target = requested;
  return std::nullopt;
}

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
    if (auto e = OverrideUnlessZero(members[i].first, *members[i].second,
                                    std::string("gripper.") + names[i])) {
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
  if (auto e = ResolveRoute(request, out)) return *e;
  if (request.target().kind_case() == v1::Target::kClassName) {
    out.target_class = request.target().class_name();
  }
  if (auto e = ConvertMethodOverrides(request.segmentation_methods(), out.method_overrides)) {
    return *e;
  }
  if (auto e = ConvertArms(request.arms(), out.arms)) return *e;
  if (auto e = ConvertViewPoses(request, out)) return *e;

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
  if (out.route == PlanRoute::kMultiView) {
    if (auto e = ApplyMultiViewSegmentation(request.segmentation(), out)) return *e;
  } else if (auto e = ApplySegmentation(request.segmentation(), out.planner_config)) {
    return *e;
  }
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

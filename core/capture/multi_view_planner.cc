#include "core/capture/multi_view_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/antipodal/antipodal_grasp_sampler.h"
#include "core/capture/virtual_depth_camera.h"
#include "core/capture/virtual_views.h"
#include "core/grasp/rank_grasps.h"

namespace graspd {
namespace {

bool IsStop(const Error& e) {
  return e.code == ErrorCode::kDeadlineExceeded || e.code == ErrorCode::kCancelled;
}

void SetApproachKind(const Eigen::Vector3d& up, Grasp* g) {
  const Eigen::Vector3d approach = g->X_FG.linear().col(2);
  g->approach = approach.dot(-up) >= std::cos(M_PI / 4) ? ApproachKind::kTop : ApproachKind::kSide;
}

// Splat and closing radii from the mean point spacing on the box's surface,
// in pixels at the viewing distance.
void AutoRadii(const PointCloud& object, const OrientedBox& box, double distance_m,
               const VirtualViewOptions& o, int* splat, int* close) {
  const Eigen::Vector3d s = box.size_m;
  const double area = 2.0 * (s.x() * s.y() + s.y() * s.z() + s.z() * s.x());
  const double spacing = std::sqrt(area / std::max<double>(1.0, object.size()));
  const double spacing_px = spacing * o.intrinsics.fx_px / distance_m;
  *splat = o.splat_radius_px >= 0
               ? o.splat_radius_px
               : std::clamp(static_cast<int>(std::lround(0.5 * spacing_px)), 0, 6);
  *close = o.close_radius_px >= 0 ? o.close_radius_px
                                  : std::clamp(static_cast<int>(std::ceil(spacing_px)), 1, 24);
}

Result<MultiViewPlan> PlanAntipodal(const PointCloud& object_W, const Plane& ground_W,
                                    const OrientedBox& box_W, const Gripper& gripper,
                                    const VirtualViewOptions& options, const StopToken& stop) {
  MultiViewPlan plan;
  CaptureViewGrasps view;
  view.view = "antipodal";
  const double radius = 0.5 * box_W.size_m.norm();
  AntipodalRequest request;
  request.object = &object_W;
  request.support_plane_F = ground_W;
  request.gripper = gripper;
  request.sensor_origin_F =
      box_W.X_FB.translation() +
      FitDistance(radius, options.intrinsics, options.distance_margin) * ground_W.normal;
  const auto t = std::chrono::steady_clock::now();
  Result<AntipodalResult> sampled = SampleAntipodalGrasps(request, AntipodalSamplerConfig{}, stop);
  if (!sampled.ok()) return sampled.error();
  view.plan_ms = MillisecondsSince(t);
  view.candidates = sampled->grasps.size();
  for (Grasp g : sampled->grasps) {
    if (GripperReachesBelowPlane(g, gripper, ground_W, options.below_plane_tolerance_m)) {
      ++view.rejected_below_plane;
      continue;
    }
    if (view.grasps_W.size() < static_cast<std::size_t>(std::max(0, options.max_grasps_per_view))) {
      view.grasps_W.push_back(std::move(g));
    }
  }
  if (view.grasps_W.empty()) {
    view.reason =
        sampled->reason.empty() ? "every grasp reaches below the ground plane" : sampled->reason;
  }
  plan.grasps_W = view.grasps_W;
  plan.timings.push_back({"plan", view.plan_ms});
  plan.reason = view.reason;
  plan.views.push_back(std::move(view));
  return plan;
}

}  // namespace

bool GripperReachesBelowPlane(const Grasp& grasp_W, const Gripper& gripper, const Plane& ground_W,
                              double tolerance_m) {
  const double half = 0.5 * grasp_W.opening_m;
  for (double side : {-1.0, 1.0}) {
    for (double x : {half, half + gripper.finger_thickness_m}) {
      for (double y : {-0.5 * gripper.finger_width_m, 0.5 * gripper.finger_width_m}) {
        for (double z : {-gripper.finger_depth_m, 0.0}) {
          const Eigen::Vector3d p_W = grasp_W.X_FG * Eigen::Vector3d(side * x, y, z);
          if (ground_W.SignedDistance(p_W) < -tolerance_m) return true;
        }
      }
    }
  }
  return false;
}

Result<MultiViewPlan> PlanMultiView(const PointCloud& object_W, const Plane& ground_W,
                                    const OrientedBox& box_W, const Gripper& gripper,
                                    const DepthGraspPlanner* planner,
                                    const VirtualViewOptions& options, const StopToken& stop) {
  if (planner == nullptr) {
    return PlanAntipodal(object_W, ground_W, box_W, gripper, options, stop);
  }
  MultiViewPlan plan;
  const Eigen::Vector3d center = box_W.X_FB.translation();
  const double radius = 0.5 * box_W.size_m.norm();
  const double distance = FitDistance(radius, options.intrinsics, options.distance_margin);
  const std::vector<VirtualView> views =
      MakeVirtualViews(center, ground_W.normal, distance, std::max(1, options.view_count),
                       options.tilt_deg, box_W.X_FB.linear().col(0));
  VirtualDepthOptions render;
  AutoRadii(object_W, box_W, distance, options, &render.splat_radius_px, &render.close_radius_px);
  render.background_W = ground_W;
  double render_ms = 0, inpaint_ms = 0, plan_ms = 0;
  const int w = static_cast<int>(options.intrinsics.width_px);
  const int h = static_cast<int>(options.intrinsics.height_px);
  for (const VirtualView& v : views) {
    if (MaybeError e = stop.Check("plan " + v.name)) return *e;
    CaptureViewGrasps out;
    out.view = v.name;
    out.X_WC = v.X_WC;
    auto t = std::chrono::steady_clock::now();
    RenderedDepth rendered =
        RenderVirtualDepth(object_W.points, v.X_WC, options.intrinsics, render);
    out.render_ms = MillisecondsSince(t);
    t = std::chrono::steady_clock::now();
    InpaintHoles(&rendered);
    out.inpaint_ms = MillisecondsSince(t);
    out.hole_pixels = rendered.hole_pixels;
    if (rendered.object_box) {
      const ImageBox& b = *rendered.object_box;
      const int x0 = std::max(0, b.x - 4), y0 = std::max(0, b.y - 4);
      const int x1 = std::min(w, b.x + b.width + 4), y1 = std::min(h, b.y + b.height + 4);
      DepthPlanRequest request;
      request.depth = &rendered.depth;
      request.intrinsics = options.intrinsics;
      request.target_box = ImageBox{x0, y0, x1 - x0, y1 - y0};
      // The input is the square around the object: the rendered table has no
      // edges to fake, and networks then see the object at their resolution.
      request.crop_to_target = true;
      request.max_grasps = options.planner_candidates;
      request.gripper = gripper;
      t = std::chrono::steady_clock::now();
      Result<DepthPlanResult> planned = planner->Plan(request, stop);
      out.plan_ms = MillisecondsSince(t);
      if (!planned.ok()) {
        if (IsStop(planned.error())) return planned.error();
        out.reason = "planner: " + planned.error().message;
      } else {
        out.candidates = planned->grasps_C.size();
        for (Grasp g : planned->grasps_C) {
          g.X_FG = v.X_WC * g.X_FG;
          g.image_grasp.reset();  // the virtual image is not returned
          SetApproachKind(ground_W.normal, &g);
          if (GripperReachesBelowPlane(g, gripper, ground_W, options.below_plane_tolerance_m)) {
            ++out.rejected_below_plane;
          } else if (out.grasps_W.size() <
                     static_cast<std::size_t>(std::max(0, options.max_grasps_per_view))) {
            out.grasps_W.push_back(std::move(g));
          }
        }
        if (out.grasps_W.empty()) {
          out.reason = !planned->reason.empty() && out.candidates == 0
                           ? planned->reason
                           : "every grasp reaches below the ground plane";
        }
      }
    } else {
      out.reason = "the object is not in this view";
    }
    render_ms += out.render_ms;
    inpaint_ms += out.inpaint_ms;
    plan_ms += out.plan_ms;
    if (!out.grasps_W.empty()) plan.grasps_W.push_back(out.grasps_W.front());
    plan.views.push_back(std::move(out));
  }
  RankGrasps(plan.grasps_W);
  plan.timings = {{"render", render_ms}, {"inpaint", inpaint_ms}, {"plan", plan_ms}};
  if (plan.grasps_W.empty()) plan.reason = "no view gave a grasp clear of the ground plane";
  return plan;
}

}  // namespace graspd

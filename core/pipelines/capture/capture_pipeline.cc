// ReconstructCapture (pipeline D end to end) and PlanCaptureCloud, its stages after the
// cloud (capture_pipeline.h).
#include "core/pipelines/capture/capture_pipeline.h"

#include <chrono>

#include "core/capture/ground_object_extractor.h"
#include "core/capture/knn_outlier_filter.h"
#include "core/capture/multi_view_planner.h"
#include "core/segmentation/oriented_box_fitter.h"

namespace graspd {
namespace {

using Clock = std::chrono::steady_clock;

MaybeError ValidateOptions(const CaptureOptions& o) {
  const CaptureCleaningOptions& c = o.cleaning;
  if (!(c.plane_distance_m > 0) || !std::isfinite(c.plane_distance_m)) {
    return InvalidArgument("cleaning.plane_distance_m", "must be finite and positive");
  }
  if (!std::isfinite(c.min_height_above_plane_m) || c.min_height_above_plane_m < 0) {
    return InvalidArgument("cleaning.min_height_above_plane_m", "must be finite and not negative");
  }
  const VirtualViewOptions& v = o.views;
  if (v.view_count < 1 || v.view_count > 64) {
    return InvalidArgument("views.view_count", "must be in [1, 64]");
  }
  if (!(v.tilt_deg >= 0 && v.tilt_deg < 90)) {
    return InvalidArgument("views.tilt_deg", "must be in [0, 90)");
  }
  const PinholeIntrinsics& k = v.intrinsics;
  if (k.width_px == 0 || k.height_px == 0 || k.width_px > 8192 || k.height_px > 8192 ||
      !(k.fx_px > 0) || !(k.fy_px > 0) || !std::isfinite(k.cx_px) || !std::isfinite(k.cy_px)) {
    return InvalidArgument("views.intrinsics",
                           "needs a size in [1, 8192] and positive focal lengths");
  }
  if (!(v.distance_margin >= 1.0) || !std::isfinite(v.distance_margin)) {
    return InvalidArgument("views.distance_margin", "must be finite and at least 1");
  }
  if (v.max_grasps_per_view < 1) {
    return InvalidArgument("views.max_grasps_per_view", "must be at least 1");
  }
  return std::nullopt;
}

MaybeError ValidateInput(const Gripper& gripper, const std::optional<Eigen::Vector3d>& up_W,
                         const CaptureOptions& options) {
  if (MaybeError e = ValidateGripper(gripper, "gripper")) return e;
  if (MaybeError e = ValidateOptions(options)) return e;
  if (up_W && (!up_W->allFinite() || up_W->norm() < 1e-9)) {
    return InvalidArgument("up_W", "must be a finite non-zero vector");
  }
  return std::nullopt;
}

}  // namespace

Result<CaptureResult> ReconstructCapture(const CaptureInput& input, const CaptureOptions& options,
                                         const DepthGraspPlanner* planner, const StopToken& stop) {
  if (MaybeError e = ValidateInput(input.gripper, input.up_W, options)) return *e;
  const auto t_all = Clock::now();
  CaptureCloudInput cloud_input;
  cloud_input.frame_id = input.frame_id;
  cloud_input.up_W = input.up_W;
  cloud_input.gripper = input.gripper;
  for (const CaptureFrame& f : input.frames) cloud_input.X_WC.push_back(f.X_WC);

  // 1. The cloud: given, or by structure from motion.
  std::vector<StageTiming> sfm_timings;
  std::size_t frames_used = 0;
  std::vector<std::string> warnings;
  std::optional<PointCloud> sparse_W;
  if (input.cloud_W) {
    if (input.cloud_W->CountFinite() == 0) {
      return InvalidArgument("cloud", "empty or without a finite point");
    }
  } else {
    Result<SparseReconstruction> sparse =
        ReconstructSparse(input.frames, input.camera, options.sfm, stop);
    if (!sparse.ok()) return sparse.error();
    for (const StageTiming& t : sparse->timings) {
      // "sfm_features" → "sfm.features".
      const bool prefixed = t.stage.rfind("sfm_", 0) == 0;
      std::string stage = "sfm.";
      stage.append(t.stage.substr(prefixed ? 4 : 0));
      sfm_timings.push_back({std::move(stage), t.ms});
    }
    frames_used = sparse->frames_used;
    warnings = std::move(sparse->warnings);
    if (sparse->points_W.CountFinite() == 0) {
      CaptureResult result;
      result.timings = std::move(sfm_timings);
      result.frames_used = frames_used;
      result.warnings = std::move(warnings);
      result.reason = "structure from motion found no points";
      return result;
    }
    sparse_W = std::move(sparse->points_W);
  }

  // 2. … 6. The ground, the object, its box, the views and their grasps.
  Result<CaptureResult> result = PlanCaptureCloud(input.cloud_W ? *input.cloud_W : *sparse_W,
                                                  cloud_input, options, planner, stop);
  if (!result.ok()) return result;
  result->frames_used = frames_used;
  result->warnings = std::move(warnings);
  result->timings.insert(result->timings.begin(), sfm_timings.begin(), sfm_timings.end());
  result->timings.push_back({"total", MillisecondsSince(t_all)});
  return result;
}

Result<CaptureResult> PlanCaptureCloud(const PointCloud& cloud_W, const CaptureCloudInput& input,
                                       const CaptureOptions& options,
                                       const DepthGraspPlanner* planner, const StopToken& stop) {
  if (MaybeError e = ValidateInput(input.gripper, input.up_W, options)) return *e;
  CaptureResult result;
  const std::vector<Pose>& cameras = input.X_WC;

  // Only finite points inside the workspace from here on (indices below refer to `points`).
  std::vector<Eigen::Vector3f> points;
  std::vector<Rgb> colors;
  points.reserve(cloud_W.size());
  const bool colored = cloud_W.has_colors();
  for (std::size_t i = 0; i < cloud_W.size(); ++i) {
    const Eigen::Vector3f& p = cloud_W.points[i];
    if (!IsFinite(p) || (input.workspace_W && !input.workspace_W->Contains(p))) continue;
    points.push_back(p);
    if (colored) colors.push_back(cloud_W.colors[i]);
  }
  result.sparse_points = points.size();
  if (points.empty()) {
    result.reason =
        input.workspace_W ? "no finite point inside the workspace" : "no finite point in the cloud";
    return result;
  }
  if (MaybeError e = stop.Check("plane")) return *e;

  // 2. Ground plane.
  StageClock clock(result.timings);
  GroundPlaneOptions plane_options;
  plane_options.distance_m = options.cleaning.plane_distance_m;
  const std::optional<GroundPlane> ground =
      EstimateGroundPlane(points, plane_options, input.up_W, cameras);
  clock.Lap("plane");
  if (!ground) {
    result.reason = "no ground plane in the cloud";
    return result;
  }
  result.ground_W = ground->plane_W;
  result.ground_inliers = ground->inliers.size();
  if (MaybeError e = stop.Check("outliers")) return *e;

  // 3. kNN outlier removal.
  clock.Restart();
  KnnOutlierOptions knn;
  knn.k = options.cleaning.knn_k;
  knn.epsilon_m = options.cleaning.knn_epsilon_m;
  Result<KnnOutlierResult> kept = RemoveKnnOutliers(points, knn, "cleaning");
  if (!kept.ok()) return kept.error();
  result.outliers_removed = kept->removed;
  clock.Lap("outliers");
  if (MaybeError e = stop.Check("object")) return *e;

  // 4. The object.
  clock.Restart();
  ObjectExtractionOptions object_options;
  object_options.min_height_above_plane_m = options.cleaning.min_height_above_plane_m;
  object_options.plane_distance_m = options.cleaning.plane_distance_m;
  const ExtractedObject object = ExtractObject(points, kept->kept, ground->plane_W,
                                               EstimateCaptureFocus(cameras), object_options);
  clock.Lap("object");
  if (object.indices.empty()) {
    result.reason = object.reason;
    return result;
  }
  std::vector<Eigen::Vector3f> object_points;
  std::vector<Rgb> object_colors;
  object_points.reserve(object.indices.size());
  for (std::uint32_t i : object.indices) {
    object_points.push_back(points[i]);
    if (!colors.empty()) object_colors.push_back(colors[i]);
  }
  result.object_W = PointCloud::Unorganized(std::move(object_points), input.frame_id);
  result.object_W.colors = std::move(object_colors);

  // 5. Its box, standing on the ground.
  clock.Restart();
  std::vector<std::uint32_t> all(result.object_W.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
  result.object_box_W =
      FitSupportAlignedBox(result.object_W.points, all, ground->plane_W, 0.0, true).box;
  clock.Lap("box");

  // 6. Views and grasps.
  Result<MultiViewPlan> plan = PlanMultiView(result.object_W, ground->plane_W, result.object_box_W,
                                             input.gripper, planner, options.views, stop);
  if (!plan.ok()) return plan.error();
  for (const StageTiming& s : plan->timings) result.timings.push_back(s);
  result.views = std::move(plan->views);
  result.grasps_W = std::move(plan->grasps_W);
  for (Grasp& g : result.grasps_W) g.planner = g.planner.empty() ? "capture" : g.planner;
  if (result.grasps_W.empty()) result.reason = plan->reason;
  return result;
}

}  // namespace graspd

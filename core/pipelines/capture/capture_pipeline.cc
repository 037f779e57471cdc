// ReconstructCapture: pipeline D end to end (capture_pipeline.h).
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

}  // namespace

Result<CaptureResult> ReconstructCapture(const CaptureInput& input, const CaptureOptions& options,
                                         const DepthGraspPlanner* planner, const StopToken& stop) {
  if (MaybeError e = ValidateGripper(input.gripper, "gripper")) return *e;
  if (MaybeError e = ValidateOptions(options)) return *e;
  if (input.up_W && (!input.up_W->allFinite() || input.up_W->norm() < 1e-9)) {
    return InvalidArgument("up_W", "must be a finite non-zero vector");
  }
  CaptureResult result;
  const auto t_all = Clock::now();
  std::vector<Pose> cameras;
  for (const CaptureFrame& f : input.frames) cameras.push_back(f.X_WC);

  // 1. The cloud: given, or by structure from motion.
  PointCloud cloud;
  if (input.cloud_W) {
    if (input.cloud_W->CountFinite() == 0) {
      return InvalidArgument("cloud", "empty or without a finite point");
    }
    cloud = *input.cloud_W;
  } else {
    Result<SparseReconstruction> sparse =
        ReconstructSparse(input.frames, input.camera, options.sfm, stop);
    if (!sparse.ok()) return sparse.error();
    for (const StageTiming& t : sparse->timings) {
      // "sfm_features" → "sfm.features".
      const bool prefixed = t.stage.rfind("sfm_", 0) == 0;
      result.timings.push_back({"sfm." + t.stage.substr(prefixed ? 4 : 0), t.ms});
    }
    result.frames_used = sparse->frames_used;
    result.warnings = sparse->warnings;
    cloud = std::move(sparse->points_W);
  }
  // Only finite points from here on (indices below refer to `points`).
  std::vector<Eigen::Vector3f> points;
  std::vector<Rgb> colors;
  points.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!IsFinite(cloud.points[i])) continue;
    points.push_back(cloud.points[i]);
    if (cloud.has_colors()) colors.push_back(cloud.colors[i]);
  }
  result.sparse_points = points.size();
  if (points.empty()) {
    result.reason = "structure from motion found no points";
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
  object_points.reserve(object.indices.size());
  for (std::uint32_t i : object.indices) {
    object_points.push_back(points[i]);
    if (!colors.empty()) result.object_W.colors.push_back(colors[i]);
  }
  std::vector<Rgb> object_colors = std::move(result.object_W.colors);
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
  result.timings.push_back({"total", MillisecondsSince(t_all)});
  return result;
}

}  // namespace graspd

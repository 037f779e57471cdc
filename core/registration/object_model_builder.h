#pragma once
// Registers an object's segmented views over time into one model (pipeline
// B): each view arrives in the world frame W (the caller applied its camera
// pose X_WC) and is refined onto the model by ICP (view -> model, starting from
// the identity). The model is voxel-bounded: one point per voxel, the running
// mean of every merged view point in it.
//
// Measures of an alignment (all at max_correspondence_m, after ICP): overlap,
// the fraction of view points with a model point within that distance;
// fitness, the RMS distance of those points; agreement, of the view points
// with a model point within 3x that distance, the fraction within it. The
// view "matches" when overlap >= min_overlap, fitness <= max_fitness_m and
// agreement >= min_agreement.
// What the agreement tells apart, measured (object_model_agreement_test,
// bench/RESULTS.md, pipeline B): views of the same content that share
// min_overlap agree 0.78-1.0 (96 rendered tabletop views from a moving
// camera at these defaults 0.79-1.0, 5% quantile 0.96; 8 slambook2 room
// view pairs at 1 cm voxels, 3 cm pairing 0.78-0.93); views sharing less
// agree anywhere in 0.03-0.80 (12 slambook2 pairs: the view's part beyond
// the model's edge lies near it, not on it). Other rooms slid onto a room agree 0-0.70
// where their fit is within the correction limits, so min_agreement sits in
// that gap (its middle is 0.74). At the tabletop there is no gap: another
// object where the model was agrees anywhere in 0-1 (median 0.76 over 552
// swaps), as a smaller object's visible surface slid onto part of a larger
// model lies on it. There the correction limits reject half the swaps (and
// restart_after_rejections then restarts), and 9 of the 552 were merged.
// Free space would separate them (the model points the new camera sees
// past, which needs the view's camera pose and depth frame, not in this
// API). Measured in that test: the camera sees past at most 12% of the
// model's points that fall in its frame for same content at the tabletop
// (30% in the rooms, whose poses are approximate; other rooms 38% or more),
// and a limit there would have caught 8 of the 9 merged swaps.
//
// Each view gets one of three verdicts:
//  - accepted (merged, corrected by ICP): it matches after ICP from the
//    identity, and the correction is within max_rotation_deg and
//    max_translation_m (translation = how far it moves the view's centroid).
//  - rejected (model unchanged; the reason names the threshold): a corrupted
//    pose — the view matches, but only after a correction beyond those
//    thresholds (the content is the model's, displaced) — or a partial match
//    (overlap in [restart_overlap, min_overlap) or fitness too high, with
//    enough agreement).
//  - restarted (the model becomes this view, uncorrected): a scene change —
//    no alignment within the search's reach matches, and either the overlap is
//    below restart_overlap (nothing of the view is where the model is: moved
//    beyond the reach, or other content) or the agreement is below
//    min_agreement (different content where the model is); or the
//    restart_after_rejections-th consecutive rejection.
// The search, run only when ICP from the identity does not match: ICP at
// correspondence distances search_distance_m, search_distance_m / 2, ... down
// to max_correspondence_m, from the identity. Its result counts only if it
// moved the view's centroid by at most search_distance_m (farther, it slid
// into an unrelated fit). So a pose error up to about search_distance_m is
// recognised and rejected, a displacement well beyond it restarts. ICP and the
// measures use an even subsample of at most 2000 view points (the whole view is
// merged). A view must share min_overlap of its points with the model to be
// merged: views of a moving camera have to overlap that much.
// Not thread-safe: one builder per session, used by one thread at a time.

#include <cstdint>
#include <memory>
#include <string>

#include "core/cloud/point_cloud.h"
#include "core/common/geometry.h"
#include "core/common/result.h"

namespace graspd {

struct ObjectModelConfig {
  double voxel_size_m = 0.005;         // model and incoming views
  double max_correspondence_m = 0.02;  // ICP pairing distance
  int icp_iterations = 40;
  bool use_gicp = false;           // generalized ICP instead of point-to-point
  double max_rotation_deg = 10.0;  // accept: ICP correction below these
  double max_translation_m = 0.05;
  double max_fitness_m = 0.01;             // accept: RMS inlier distance below this
  double min_overlap = 0.3;                // fraction of view points with a model neighbour
  double restart_overlap = 0.1;            // below this after the search: scene change
  double min_agreement = 0.75;             // match needs it; below it: scene change
  double search_distance_m = 0.2;          // coarse ICP reach; 0 = no search
  int restart_after_rejections = 3;        // consecutive rejections restart the model
  std::size_t max_model_points = 200'000;  // voxel edge doubled until within this
};

enum class ViewStatus { kInitialized, kAccepted, kRejected, kRestarted };
const char* ViewStatusName(ViewStatus status);  // "initialized", "accepted", ...

struct ModelUpdate {
  ViewStatus status = ViewStatus::kInitialized;
  std::string reason;          // why rejected or restarted; names the threshold
  double fitness_m = 0.0;      // RMS distance of the view's inliers after ICP
  double overlap = 0.0;        // fraction of view points paired with the model
  double agreement = 0.0;      // of the view points near the model, the fraction on it
  double rotation_deg = 0.0;   // angle of the ICP correction
  double translation_m = 0.0;  // how far the correction moves the view's centroid
  // The correction ICP found (p_W corrected = X p_W), also when not applied;
  // identity for the first view.
  Pose X_WV_correction = Pose::Identity();
  std::size_t view_points = 0;   // after downsampling
  std::size_t model_points = 0;  // after this update
  std::size_t views_in_model = 0;
  OrientedBox collision_box_W;  // PCA 3-D box of the model
  Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();
};

class ObjectModelBuilder {
 public:
  explicit ObjectModelBuilder(ObjectModelConfig config = {});
  ~ObjectModelBuilder();
  ObjectModelBuilder(ObjectModelBuilder&&) noexcept;
  ObjectModelBuilder& operator=(ObjectModelBuilder&&) noexcept;

  // Views are downsampled on the model's voxel grid first. INVALID_ARGUMENT
  // naming `field` for an inconsistent cloud or one with fewer than 10 finite
  // points, or "config.<member>" for an invalid config (the model is unchanged).
  Result<ModelUpdate> AddView(const PointCloud& view_W, const std::string& field = "view");

  const PointCloud& model() const;  // frame W ("W"), unorganized, no colours
  void Reset();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// INVALID_ARGUMENT naming the member for a config the builder cannot run with.
MaybeError ValidateObjectModelConfig(const ObjectModelConfig& config);

}  // namespace graspd

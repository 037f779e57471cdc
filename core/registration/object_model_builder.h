#pragma once
// Registers an object's segmented views over time into one model (pipeline
// B): each view arrives in the world frame W (the caller applied its camera
// pose X_WC) and is refined onto the model by ICP. It is accepted only when
// the ICP correction is below the rotation and translation thresholds and its
// fitness below the fitness threshold; a view that differs too much (too
// little overlap with the model, or repeated rejections) restarts the model
// from it. The model is voxel-bounded (one point per voxel). Not thread-safe:
// one builder per session, used by one thread at a time.

#include <cstdint>
#include <memory>
#include <string>

#include "core/cloud/point_cloud.h"
#include "core/common/geometry.h"
#include "core/common/result.h"

namespace graspd {

struct ObjectModelConfig {
  double voxel_size_m = 0.005;             // model and incoming views
  double max_correspondence_m = 0.02;      // ICP pairing distance
  int icp_iterations = 40;
  bool use_gicp = false;                   // generalized ICP instead of point-to-point
  double max_rotation_deg = 10.0;          // accept: ICP correction below these
  double max_translation_m = 0.05;
  double max_fitness_m = 0.01;             // accept: RMS inlier distance below this
  double min_overlap = 0.3;                // fraction of view points with a model neighbour
  int restart_after_rejections = 3;        // consecutive rejections restart the model
  std::size_t max_model_points = 200'000;  // voxel grid coarsened beyond this
};

enum class ViewStatus { kInitialized, kAccepted, kRejected, kRestarted };
const char* ViewStatusName(ViewStatus status);  // "initialized", "accepted", ...

struct ModelUpdate {
  ViewStatus status = ViewStatus::kInitialized;
  std::string reason;          // why rejected or restarted
  double fitness_m = 0.0;      // RMS distance of the view's inliers after ICP
  double overlap = 0.0;        // fraction of view points paired with the model
  double rotation_deg = 0.0;   // ICP correction applied to the view
  double translation_m = 0.0;
  Pose X_WV_correction = Pose::Identity();
  std::size_t view_points = 0;   // after downsampling
  std::size_t model_points = 0;  // after this update
  std::size_t views_in_model = 0;
  OrientedBox collision_box_W;   // PCA 3-D box of the model
  Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();
};

class ObjectModelBuilder {
 public:
  explicit ObjectModelBuilder(ObjectModelConfig config = {});
  ~ObjectModelBuilder();
  ObjectModelBuilder(ObjectModelBuilder&&) noexcept;
  ObjectModelBuilder& operator=(ObjectModelBuilder&&) noexcept;

  // INVALID_ARGUMENT naming `field` for an inconsistent cloud or one with
  // fewer than 10 finite points (the model is unchanged).
  Result<ModelUpdate> AddView(const PointCloud& view_W, const std::string& field = "view");

  const PointCloud& model() const;  // frame W
  void Reset();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// INVALID_ARGUMENT naming the member for a config the builder cannot run with.
MaybeError ValidateObjectModelConfig(const ObjectModelConfig& config);

}  // namespace graspd

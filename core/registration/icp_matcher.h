#pragma once
// Internal to core/registration: ICP of one view onto the model, and the
// overlap / fitness of an alignment, behind a PCL-free interface (PCL stays
// in the .cc). The model's kd-tree is built once and shared by ICP and the
// scoring. Not thread-safe.

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace graspd::internal {

struct AlignmentScore {
  std::size_t inliers = 0;  // view points with a model point within the distance
  std::size_t nearby = 0;   // view points with a model point within 3x the distance
  double overlap = 0.0;     // inliers / view points
  double fitness_m = 0.0;   // RMS distance of the inliers to their nearest model point
};

class IcpMatcher {
 public:
  // model_W: the target; view_W: the source. Both non-empty and finite. ICP
  // and the scores use an even subsample of at most kMaxSourcePoints of the
  // view: enough to fix six degrees of freedom, and it bounds the time a view
  // costs whatever its size.
  static constexpr std::size_t kMaxSourcePoints = 2000;
  IcpMatcher(const std::vector<Eigen::Vector3f>& model_W,
             const std::vector<Eigen::Vector3f>& view_W, bool use_gicp);
  ~IcpMatcher();
  IcpMatcher(const IcpMatcher&) = delete;
  IcpMatcher& operator=(const IcpMatcher&) = delete;

  // The correction X (applied to the view: p ↦ X p) refined from `guess` by
  // ICP with pairs up to max_correspondence_m; `guess` when ICP cannot run
  // (fewer than 3 pairs) or fails.
  Eigen::Isometry3d Refine(const Eigen::Isometry3d& guess, double max_correspondence_m,
                           int iterations);
  AlignmentScore Score(const Eigen::Isometry3d& X, double max_distance_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspd::internal

#pragma once
// What one depth view says is empty: the space between the sensor and the first surface it saw
// along each ray. Rays are binned by direction from the sensor as a pinhole camera would: on the
// image plane of a virtual camera looking at the points' centroid, bins of `bin_rad` (4 mrad,
// about two pixels of a VGA depth camera, so that few bins of a seen surface stay empty; rays
// more than 80 degrees off that axis are not binned); each bin keeps the nearest range seen in it.
// A point is known free when its bin's nearest surface lies farther than the point by more than a
// tolerance; a bin nothing was seen in (dropouts, sky) says nothing, so a point there is unknown,
// never free (core/completion/support_extrusion.h relies on that). Units: metres, radians; points
// and the sensor position in one frame F. Immutable after construction; thread-safe to query.

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace graspd {

class FreeSpaceMap {
 public:
  // `points_F`: the view's observed surface points (non-finite ones are skipped).
  FreeSpaceMap(const std::vector<Eigen::Vector3f>& points_F, const Eigen::Vector3d& sensor_F,
               double bin_rad = 0.004);

  // True when the view saw through `p_F`: the nearest surface seen in its direction lies more than
  // `tolerance_m` beyond it.
  bool IsFree(const Eigen::Vector3d& p_F, double tolerance_m) const;

  std::size_t bins() const { return nearest_range_m_.size(); }

 private:
  // std::nullopt for a ray too far off the virtual camera's axis.
  std::optional<std::uint64_t> Key(const Eigen::Vector3d& ray) const;

  Eigen::Vector3d sensor_F_;
  Eigen::Vector3d right_, down_, forward_;  // the virtual camera's axes
  double bin_rad_;
  std::unordered_map<std::uint64_t, float> nearest_range_m_;
};

}  // namespace graspd

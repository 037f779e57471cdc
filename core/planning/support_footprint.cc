#include "core/planning/support_footprint.h"

#include "core/segmentation/convex_hull_2d.h"
#include "core/segmentation/voxel_key.h"

namespace graspd {

SupportFootprint::SupportFootprint(const std::vector<Eigen::Vector3f>& points,
                                   const std::vector<std::uint32_t>& inliers, const Plane& plane) {
  e1_ = plane.normal.unitOrthogonal();
  e2_ = plane.normal.cross(e1_);
  // Deduplicate on a 1 cm grid first: the hull only needs the outline, and
  // tens of thousands of inliers would make the sort dominate.
  constexpr float kInvCell = 100.0f;
  internal::CellIndexMap seen(inliers.size() / 8 + 16);
  std::vector<Eigen::Vector2d> grid;
  for (auto i : inliers) {
    const Eigen::Vector2d q = ToPlane(points[i].cast<double>());
    std::uint64_t key;
    if (!internal::CellKey(Eigen::Vector3f(q.x(), q.y(), 0), kInvCell, &key)) continue;
    bool inserted = false;
    seen.FindOrInsert(key, &inserted);
    if (inserted) grid.push_back(q);
  }
  hull_ = ConvexHull2d(std::move(grid));
}

bool SupportFootprint::Supports(const Eigen::Vector3d& p_F) const {
  return InsideConvexPolygon(hull_, ToPlane(p_F));
}

}  // namespace graspd

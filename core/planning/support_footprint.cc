#include "core/planning/support_footprint.h"

#include <algorithm>
#include <limits>

#include "core/segmentation/convex_hull_2d.h"

namespace graspd {

SupportFootprint::SupportFootprint(const std::vector<Eigen::Vector3f>& points,
                                   const std::vector<std::uint32_t>& inliers, const Plane& plane) {
  e1_ = plane.normal.unitOrthogonal();
  e2_ = plane.normal.cross(e1_);
  if (inliers.empty()) return;
  // Only the outline matters: per 1 cm column along e1 keep the extreme points
  // along e2. The hull of those equals the hull of all inliers to within the
  // column width, and costs O(N) instead of sorting tens of thousands of points.
  constexpr double kColumn = 0.01;
  std::vector<Eigen::Vector2d> q(inliers.size());
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (std::size_t k = 0; k < inliers.size(); ++k) {
    q[k] = ToPlane(points[inliers[k]].cast<double>());
    lo = std::min(lo, q[k].x());
    hi = std::max(hi, q[k].x());
  }
  const auto columns = static_cast<std::size_t>(std::min((hi - lo) / kColumn, 1e6)) + 1;
  std::vector<int> low(columns, -1), high(columns, -1);
  for (std::size_t k = 0; k < q.size(); ++k) {
    const auto c = std::min(columns - 1, static_cast<std::size_t>((q[k].x() - lo) / kColumn));
    if (low[c] < 0 || q[k].y() < q[low[c]].y()) low[c] = static_cast<int>(k);
    if (high[c] < 0 || q[k].y() > q[high[c]].y()) high[c] = static_cast<int>(k);
  }
  std::vector<Eigen::Vector2d> outline;
  for (std::size_t c = 0; c < columns; ++c) {
    if (low[c] >= 0) outline.push_back(q[low[c]]);
    if (high[c] >= 0 && high[c] != low[c]) outline.push_back(q[high[c]]);
  }
  hull_ = ConvexHull2d(std::move(outline));
}

bool SupportFootprint::Supports(const Eigen::Vector3d& p_F) const {
  return InsideConvexPolygon(hull_, ToPlane(p_F));
}

}  // namespace graspd

#include "core/cloud/point_cloud.h"

#include <cmath>

namespace graspd {

std::size_t PointCloud::CountFinite() const {
  std::size_t n = 0;
  for (const auto& p : points) n += IsFinite(p) ? 1 : 0;
  return n;
}

PointCloud PointCloud::Unorganized(std::vector<Eigen::Vector3f> pts, std::string frame) {
  PointCloud c;
  c.width = static_cast<std::uint32_t>(pts.size());
  c.height = 1;
  c.points = std::move(pts);
  c.frame_id = std::move(frame);
  return c;
}

bool PointCloud::IsConsistent() const {
  return static_cast<std::size_t>(width) * height == points.size() &&
         (colors.empty() || colors.size() == points.size()) &&
         (normals.empty() || normals.size() == points.size());
}

}  // namespace graspd

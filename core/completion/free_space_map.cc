#include "core/completion/free_space_map.h"

#include <algorithm>
#include <cmath>

namespace graspd {

FreeSpaceMap::FreeSpaceMap(const std::vector<Eigen::Vector3f>& points_F,
                           const Eigen::Vector3d& sensor_F, double bin_rad)
    : sensor_F_(sensor_F), bin_rad_(bin_rad) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (const Eigen::Vector3f& p : points_F) {
    if (p.allFinite()) centroid += p.cast<double>(), ++n;
  }
  forward_ = Eigen::Vector3d::UnitZ();
  if (n > 0) forward_ = centroid / static_cast<double>(n) - sensor_F_;
  if (!(forward_.norm() > 1e-9)) forward_ = Eigen::Vector3d::UnitZ();
  forward_.normalize();
  right_ = forward_.unitOrthogonal();
  down_ = forward_.cross(right_);
  nearest_range_m_.reserve(n / 2);
  for (const Eigen::Vector3f& p : points_F) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d ray = p.cast<double>() - sensor_F_;
    const std::optional<std::uint64_t> key = Key(ray);
    if (!key) continue;
    const auto range = static_cast<float>(ray.norm());
    const auto [it, inserted] = nearest_range_m_.try_emplace(*key, range);
    if (!inserted) it->second = std::min(it->second, range);
  }
}

std::optional<std::uint64_t> FreeSpaceMap::Key(const Eigen::Vector3d& ray) const {
  // cos(80 deg): farther off the axis the image-plane bins stretch too much to mean a pixel.
  const double along = ray.dot(forward_);
  if (!(along > 0.17 * ray.norm())) return std::nullopt;
  const auto u = static_cast<std::int64_t>(std::floor(ray.dot(right_) / along / bin_rad_));
  const auto v = static_cast<std::int64_t>(std::floor(ray.dot(down_) / along / bin_rad_));
  return (static_cast<std::uint64_t>(u) << 32) ^ static_cast<std::uint32_t>(v);
}

bool FreeSpaceMap::IsFree(const Eigen::Vector3d& p_F, double tolerance_m) const {
  const Eigen::Vector3d ray = p_F - sensor_F_;
  const std::optional<std::uint64_t> key = Key(ray);
  if (!key) return false;
  const auto it = nearest_range_m_.find(*key);
  return it != nearest_range_m_.end() && it->second > ray.norm() + tolerance_m;
}

}  // namespace graspd

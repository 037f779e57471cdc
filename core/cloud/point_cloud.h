#pragma once
// The point cloud every core algorithm consumes: structure-of-arrays, metres,
// points p_FP expressed in frame `frame_id`. Organized clouds (height > 1)
// keep one entry per pixel, row-major, with NaN coordinates where the sensor
// saw nothing; unorganized clouds have height == 1 and may also hold NaNs
// (readers keep them; algorithms skip non-finite points).
// Not thread-safe for concurrent mutation; concurrent reads are fine.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace graspd {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

struct PointCloud {
  std::vector<Eigen::Vector3f> points;   // p_FP in metres; NaN = no return
  std::vector<Rgb> colors;               // empty, or one per point
  std::vector<Eigen::Vector3f> normals;  // empty, or one per point (unit)
  std::uint32_t width = 0;               // organized: columns; unorganized: size()
  std::uint32_t height = 1;              // organized: rows (> 1); unorganized: 1
  std::string frame_id;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool organized() const { return height > 1; }
  bool has_colors() const { return !colors.empty(); }
  bool has_normals() const { return !normals.empty(); }

  // Counts points whose three coordinates are finite.
  std::size_t CountFinite() const;

  // Makes an unorganized cloud of the given points (width = size, height = 1).
  static PointCloud Unorganized(std::vector<Eigen::Vector3f> pts, std::string frame = "");

  // True when the sizes agree: width * height == size and colours/normals
  // empty or of the same size.
  bool IsConsistent() const;
};

inline bool IsFinite(const Eigen::Vector3f& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

}  // namespace graspd

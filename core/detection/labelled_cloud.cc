// CutLabelledCloud: the finite points of one detection box of an organized cloud.
#include "core/detection/labelled_cloud.h"

#include <cstdint>
#include <utility>

namespace graspd {

Result<LabelledCloud> CutLabelledCloud(const PointCloud& organized, const Detection& detection,
                                       std::uint32_t id, const std::string& field) {
  if (!organized.organized() || !organized.IsConsistent()) {
    return InvalidArgument(
        field, "needs an organized cloud (height > 1, width*height points); got " +
                   std::to_string(organized.width) + "x" + std::to_string(organized.height) +
                   " with " + std::to_string(organized.size()) + " points");
  }
  const ImageBox& b = detection.box;
  const std::string box = "box " + std::to_string(b.x) + "," + std::to_string(b.y) + " " +
                          std::to_string(b.width) + "x" + std::to_string(b.height);
  if (b.width <= 0 || b.height <= 0) return InvalidArgument(field, box + " is empty");
  const std::int64_t x1 = std::int64_t{b.x} + b.width;
  const std::int64_t y1 = std::int64_t{b.y} + b.height;
  if (b.x < 0 || b.y < 0 || x1 > organized.width || y1 > organized.height) {
    return InvalidArgument(field, box + " exceeds " + std::to_string(organized.width) + "x" +
                                      std::to_string(organized.height));
  }
  LabelledCloud out;
  out.id = id;
  out.detection = detection;
  out.cloud.frame_id = organized.frame_id;
  const std::size_t capacity =
      static_cast<std::size_t>(b.width) * static_cast<std::size_t>(b.height);
  out.cloud.points.reserve(capacity);
  out.pixel_indices.reserve(capacity);
  if (organized.has_colors()) out.cloud.colors.reserve(capacity);
  if (organized.has_normals()) out.cloud.normals.reserve(capacity);
  for (auto v = static_cast<std::uint32_t>(b.y); v < static_cast<std::uint32_t>(y1); ++v) {
    for (auto u = static_cast<std::uint32_t>(b.x); u < static_cast<std::uint32_t>(x1); ++u) {
      const std::uint32_t index = v * organized.width + u;
      const Eigen::Vector3f& p = organized.points[index];
      if (!IsFinite(p)) continue;
      out.cloud.points.push_back(p);
      if (organized.has_colors()) out.cloud.colors.push_back(organized.colors[index]);
      if (organized.has_normals()) out.cloud.normals.push_back(organized.normals[index]);
      out.pixel_indices.push_back(index);
    }
  }
  out.cloud.width = static_cast<std::uint32_t>(out.cloud.points.size());
  out.cloud.height = 1;
  return out;
}

}  // namespace graspd

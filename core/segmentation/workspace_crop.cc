#include "core/segmentation/workspace_crop.h"

#include "core/common/check.h"

namespace graspd {

SampledPoints CropToWorkspace(const PointCloud& cloud,
                              const std::optional<AxisAlignedBox>& workspace, int stride) {
  GRASPD_CHECK(cloud.IsConsistent());
  GRASPD_CHECK(stride >= 1);
  SampledPoints out;
  out.reserve(cloud.size() / (static_cast<std::size_t>(stride) * stride) + 1);
  const auto keep = [&](std::uint32_t i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!IsFinite(p)) return;
    if (workspace && !workspace->Contains(p)) return;
    out.push_back(p, i);
  };
  if (cloud.organized() && stride > 1) {
    for (std::uint32_t v = 0; v < cloud.height; v += stride) {
      for (std::uint32_t u = 0; u < cloud.width; u += stride) keep(v * cloud.width + u);
    }
  } else {
    const auto n = static_cast<std::uint32_t>(cloud.size());
    for (std::uint32_t i = 0; i < n; i += stride) keep(i);
  }
  return out;
}

}  // namespace graspd

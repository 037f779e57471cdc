#pragma once
// Region-of-interest crop: the finite points of a cloud inside an optional
// axis-aligned workspace box, with their source indices. O(N), no allocation
// beyond the output. Thread-safe.

#include <optional>

#include "core/cloud/point_cloud.h"
#include "core/common/geometry.h"
#include "core/segmentation/sampled_points.h"

namespace graspd {

// Precondition: cloud.IsConsistent(). `stride` > 1 takes every stride-th
// column and row of an organized cloud (every stride-th point otherwise).
SampledPoints CropToWorkspace(const PointCloud& cloud,
                              const std::optional<AxisAlignedBox>& workspace, int stride = 1);

}  // namespace graspd

#pragma once
// Cuts a detection's box out of an organized camera-frame cloud (registered
// depth + colour) into a labelled cloud: one object candidate per box.
// Thread-safe (pure function).

#include <cstdint>
#include <string>
#include <vector>

#include "core/cloud/point_cloud.h"
#include "core/common/result.h"
#include "core/detection/object_detector.h"

namespace graspd {

struct LabelledCloud {
  std::uint32_t id = 0;  // 1-based, in detection order
  Detection detection;
  PointCloud cloud;  // unorganized, finite points of the box, colours and normals kept, same frame
  std::vector<std::uint32_t> pixel_indices;  // v * width + u of each point
};

// INVALID_ARGUMENT naming `field` when the cloud is not organized, or the box
// is empty or not fully inside the image ("box 600,20 80x40 exceeds 640x480").
Result<LabelledCloud> CutLabelledCloud(const PointCloud& organized, const Detection& detection,
                                       std::uint32_t id, const std::string& field = "target");

}  // namespace graspd

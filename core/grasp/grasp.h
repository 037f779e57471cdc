#pragma once
// A planned parallel-jaw grasp. Grasp frame G: origin midway between the
// fingertips, +z the approach direction (into the object), +x the closing
// direction, +y = z × x. X_FG is G in the cloud frame F.

#include <cstdint>
#include <optional>
#include <string>

#include "core/common/geometry.h"

namespace graspd {

enum class ApproachKind { kTop, kSide };

// The grasp drawn as a rectangle in the source image (organized clouds only).
struct ImageGrasp {
  double center_u_px = 0, center_v_px = 0;
  double angle_rad = 0;      // of the closing direction, image x towards image y
  double width_px = 0;       // opening
  double jaw_length_px = 0;  // finger width
};

struct Grasp {
  Pose X_FG = Pose::Identity();
  double opening_m = 0.0;  // commanded opening, margin included
  double force_n = 0.0;    // closing force limit
  double score = 0.0;      // higher is better, in [0, 1]
  ApproachKind approach = ApproachKind::kTop;
  std::uint32_t object_id = 0;
  std::string planner;  // which planner produced it
  std::optional<ImageGrasp> image_grasp;
};

}  // namespace graspd

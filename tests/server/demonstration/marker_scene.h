#pragma once
// Synthetic marker images for demonstration tests: ArUco markers (OpenCV's
// own drawMarker) warped into a white 640x480 image through the corners
// projected with known poses X_CM, as a pinhole camera without distortion sees
// them. The marker frame follows core/markers (centre origin, x right, y up,
// z towards the viewer).

#include <string>
#include <vector>

#include "core/common/geometry.h"

namespace graspd::testing {

struct SyntheticCamera {
  int width_px = 640, height_px = 480;
  double fx_px = 600, fy_px = 600, cx_px = 319.5, cy_px = 239.5;
};

struct PlacedMarker {
  int id = 0;
  double side_m = 0.06;
  Pose X_CM = Pose::Identity();
};

// PNG bytes of the rendered image (DICT_6X6_250).
std::string RenderMarkersPng(const SyntheticCamera& camera,
                             const std::vector<PlacedMarker>& markers);

}  // namespace graspd::testing

#include "core/generative/depth_checks.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace graspd {
namespace {

std::string Num(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

}  // namespace

double MedianValidDepth(const std::vector<float>& depth_m) {
  std::vector<float> valid;
  valid.reserve(depth_m.size() / 3 + 1);
  for (std::size_t i = 0; i < depth_m.size(); i += 3) {
    const float z = depth_m[i];
    if (std::isfinite(z) && z > 0) valid.push_back(z);
  }
  if (valid.empty()) {
    // A sparse image may have its few valid pixels between the samples.
    for (float z : depth_m) {
      if (std::isfinite(z) && z > 0) valid.push_back(z);
    }
  }
  if (valid.empty()) return std::nan("");
  auto mid = valid.begin() + static_cast<std::ptrdiff_t>(valid.size() / 2);
  std::nth_element(valid.begin(), mid, valid.end());
  return *mid;
}

MaybeError ValidateDepthPlanRequest(const DepthPlanRequest& r, bool needs_colour) {
  if (r.depth == nullptr) return InvalidArgument("rgbd.depth", "a depth image is required");
  const DepthImage& d = *r.depth;
  if (d.width_px == 0 || d.height_px == 0) return InvalidArgument("rgbd.depth", "empty image");
  if (d.depth_m.size() != std::size_t{d.width_px} * d.height_px) {
    return InvalidArgument("rgbd.depth", "has " + std::to_string(d.depth_m.size()) +
                                             " values for " + std::to_string(d.width_px) + "x" +
                                             std::to_string(d.height_px) + " pixels");
  }
  if (r.intrinsics.width_px != d.width_px || r.intrinsics.height_px != d.height_px) {
    return InvalidArgument(
        "rgbd.depth", "image is " + std::to_string(d.width_px) + "x" + std::to_string(d.height_px) +
                          " but the intrinsics say " + std::to_string(r.intrinsics.width_px) + "x" +
                          std::to_string(r.intrinsics.height_px));
  }
  if (!(r.intrinsics.fx_px > 0) || !std::isfinite(r.intrinsics.fx_px)) {
    return InvalidArgument("rgbd.intrinsics.fx_px", "must be finite and > 0");
  }
  if (!(r.intrinsics.fy_px > 0) || !std::isfinite(r.intrinsics.fy_px)) {
    return InvalidArgument("rgbd.intrinsics.fy_px", "must be finite and > 0");
  }
  if (!std::isfinite(r.intrinsics.cx_px) || !std::isfinite(r.intrinsics.cy_px)) {
    return InvalidArgument("rgbd.intrinsics.cx_px", "principal point must be finite");
  }
  if (r.color != nullptr) {
    const ColorImage& c = *r.color;
    if (c.width_px != d.width_px || c.height_px != d.height_px) {
      return InvalidArgument("rgbd.color", "size differs from the depth image");
    }
    if (c.rgb.size() != std::size_t{c.width_px} * c.height_px * 3) {
      return InvalidArgument("rgbd.color", "byte count does not match width x height x 3");
    }
  } else if (needs_colour) {
    return InvalidArgument("rgbd.color", "this planner's network needs a registered colour image");
  }
  const double median = MedianValidDepth(d.depth_m);
  if (std::isnan(median)) {
    return InvalidArgument("rgbd.depth", "no valid depth (all zero, negative or NaN)");
  }
  if (median > kMaxMedianDepthM) {
    return InvalidArgument("rgbd.depth", "median depth " + Num(median) +
                                             " m is implausible (millimetres declared as metres?)");
  }
  if (median < kMinMedianDepthM) {
    return InvalidArgument("rgbd.depth", "median depth " + Num(median) + " m is implausibly small");
  }
  if (r.target_box) {
    const ImageBox& b = *r.target_box;
    const long x1 = static_cast<long>(b.x) + b.width, y1 = static_cast<long>(b.y) + b.height;
    if (b.width <= 0 || b.height <= 0 || x1 <= 0 || y1 <= 0 ||
        b.x >= static_cast<long>(d.width_px) || b.y >= static_cast<long>(d.height_px)) {
      return InvalidArgument("target.image_box", "empty or outside the image");
    }
  }
  if (r.crop_size_px < 0) return InvalidArgument("crop_size_px", "must be >= 0");
  if (r.crop_center_px && !r.crop_center_px->allFinite()) {
    return InvalidArgument("crop_center_px", "must be finite");
  }
  return ValidateGripper(r.gripper, "gripper");
}

}  // namespace graspd

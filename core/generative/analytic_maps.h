#pragma once
// Internal (OpenCV in the interface): the analytic planner's grasp maps from
// geometry alone. Not installed; include only from core/generative .cc files.
//
// The supporting surface is the plane z = a·u + b·v + c (crop pixels) that a
// robust fit finds with the fewest points behind it; objects are the pixels
// standing more than min_height_m above it. For each of `angles` closing
// directions the object mask is scanned along that direction: a pixel's
// opening is the run of object pixels through it (the jaws close on the two
// depth edges where the height drops, whose gradients oppose), its quality
// the product of how centred it is in the run, how parallel the run's two
// edges are over the jaw length (antipodal contacts), and how close the run is
// to the narrowest one through the pixel. Each pixel keeps its best angle.

#include <opencv2/core.hpp>

namespace graspd::generative_internal {

inline constexpr int kLeftEdge = 1, kTopEdge = 2, kRightEdge = 4, kBottomEdge = 8;

struct AnalyticMapOptions {
  // Sides of the crop that are edges of the image: objects reaching them run
  // out of view (the table's far edge, the floor), so their extent is unknown
  // and they are dropped.
  int image_edges = 0;
  int angles = 16;              // closing directions over [0, π)
  double min_height_m = 0.005;  // above the supporting plane, after smoothing
  double height_sigma_px = 1.5;
  double plane_tolerance_m = 0.006;
  int min_object_area_px = 120;  // smaller blobs are noise
  double max_width_px = 1e9;     // the gripper's opening at the scene's depth
  // opening = max(run × (1 + margin_ratio) + 2, run + 2 × min_clearance_px)
  double margin_ratio = 0.2;
  double min_clearance_px = 8;
  double jaw_ratio = 0.5;  // jaw length = opening × this
};

struct AnalyticMaps {
  cv::Mat quality, angle_rad, width_px;  // CV_32F, the depth crop's size
  cv::Mat height_m, object_mask;         // for inspection and tests
};

AnalyticMaps ComputeAnalyticMaps(const cv::Mat& depth_m, const AnalyticMapOptions& options);

}  // namespace graspd::generative_internal

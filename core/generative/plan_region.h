#pragma once
// Which part of the image a depth planner looks at, and how its maps' pixels
// map back to the original image. Thread-safe (plain values).

#include <Eigen/Core>

#include "core/common/geometry.h"
#include "core/generative/depth_grasp_planner.h"

namespace graspd {

struct PlanRegion {
  ImageBox crop;                      // the input region, original pixels (inside the image)
  int map_width = 0, map_height = 0;  // the maps' size (the crop resized to it)
  ImageBox mask;                      // grasp centres allowed here, original pixels (inside crop)

  double ScaleU() const { return static_cast<double>(crop.width) / map_width; }
  double ScaleV() const { return static_cast<double>(crop.height) / map_height; }
  // Map pixel → original pixel (pixel centres correspond).
  Eigen::Vector2d ToImage(double u_map, double v_map) const;
  // The mask in map pixels (rounded outwards, clipped to the map).
  ImageBox MaskInMap() const;
};

// How a planner sizes its input. `fixed_*`: the network's input size (0 for
// the analytic planner, whose maps keep the crop's resolution); `any_size`
// with `size_multiple`: the network also takes the whole image at its own
// resolution (rounded to the multiple).
struct RegionPolicy {
  int fixed_width = 0, fixed_height = 0;
  bool any_size = false;
  int size_multiple = 1;
};

// The request's region (see DepthPlanRequest): a target box without
// crop_to_target → the whole image, masked to the box (the analytic planner,
// which has no input edges to avoid, looks at the box grown by half its size
// on each side); with crop_to_target →
// the square around the box; no target → the square crop_size_px crop (0 =
// the network's input size; the analytic planner: the whole image unless a
// crop centre is given, then 224) centred at crop_center_px or the image
// centre, shifted to lie inside the image. Precondition: the request passed
// ValidateDepthPlanRequest.
PlanRegion ChoosePlanRegion(const DepthPlanRequest& request, const RegionPolicy& policy);

}  // namespace graspd

#pragma once
// Shared post-processing of the depth planners: peaks of the quality map
// inside the region's mask → image grasps in original pixels → 6-D grasps.
// Thread-safe.

#include <string>
#include <vector>

#include "core/generative/depth_grasp_planner.h"
#include "core/generative/map_view.h"
#include "core/generative/peak_search.h"
#include "core/generative/plan_region.h"

namespace graspd {

struct GraspMapsView {
  MapView quality;    // [0, 1]
  MapView angle_rad;  // closing direction, image x towards image y
  MapView width_px;   // opening in map pixels
};

struct MapGraspOptions {
  PeakSearchOptions peaks;        // max_peaks is taken from the request
  double jaw_length_ratio = 0.5;  // jaw length = opening × this (map pixels)
};

// Ranked grasps (best first, at most request.max_grasps); `reason` says why
// when there are none.
std::vector<Grasp> GraspsFromMaps(const GraspMapsView& maps, const PlanRegion& region,
                                  const DepthPlanRequest& request, const MapGraspOptions& options,
                                  const std::string& planner_name, std::string* reason);

}  // namespace graspd

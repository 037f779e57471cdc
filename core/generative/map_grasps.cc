#include "core/generative/map_grasps.h"

#include <algorithm>

#include "core/generative/grasp_lift.h"

namespace graspd {

std::vector<Grasp> GraspsFromMaps(const GraspMapsView& maps, const PlanRegion& region,
                                  const DepthPlanRequest& request, const MapGraspOptions& options,
                                  const std::string& planner_name, std::string* reason) {
  const std::size_t wanted = request.max_grasps == 0 ? 16 : request.max_grasps;
  PeakSearchOptions peak_options = options.peaks;
  // Some peaks are dropped below (too wide, no depth): search a few more.
  peak_options.max_peaks = wanted * 4;
  const std::vector<Peak> peaks = FindPeaks(maps.quality, region.MaskInMap(), peak_options);
  std::vector<Grasp> grasps;
  std::size_t too_wide = 0;
  for (const Peak& p : peaks) {
    const double angle = maps.angle_rad.at(p.u, p.v);
    const double width_map = std::max(0.0f, maps.width_px.at(p.u, p.v));
    // Scale a map-pixel length along `angle` to original pixels.
    const double su = region.ScaleU(), sv = region.ScaleV();
    const Eigen::Vector2d along(std::cos(angle) * su, std::sin(angle) * sv);
    const Eigen::Vector2d across(-std::sin(angle) * su, std::cos(angle) * sv);
    ImageGrasp ig;
    const Eigen::Vector2d c = region.ToImage(p.u, p.v);
    ig.center_u_px = c.x();
    ig.center_v_px = c.y();
    ig.angle_rad = std::atan2(along.y(), along.x());
    ig.width_px = width_map * along.norm();
    ig.jaw_length_px = width_map * options.jaw_length_ratio * across.norm();
    std::optional<Grasp> g =
        LiftImageGrasp(ig, *request.depth, request.intrinsics, request.gripper);
    if (!g) {
      ++too_wide;
      continue;
    }
    g->score = std::clamp(static_cast<double>(p.value), 0.0, 1.0);
    g->planner = planner_name;
    grasps.push_back(std::move(*g));
    if (grasps.size() == wanted) break;
  }
  if (grasps.empty() && reason != nullptr) {
    *reason = peaks.empty() ? "no quality peak above the threshold in the target region"
                            : std::to_string(too_wide) +
                                  " peaks, all wider than the gripper opens or without depth";
  }
  return grasps;
}

}  // namespace graspd

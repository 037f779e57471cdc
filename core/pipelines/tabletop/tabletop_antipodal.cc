#include <utility>
#include <vector>

#include "core/completion/free_space_map.h"
#include "core/completion/support_extrusion.h"
#include "core/grasp/rank_grasps.h"
#include "core/pipelines/tabletop/tabletop_pipeline.h"

namespace graspd {
namespace {

// What the view saw, for the free-space map: the finite points of `cloud`; of an organized one
// every other row and column (the map's 4 mrad bins span about two pixels of a VGA camera).
std::vector<Eigen::Vector3f> ViewPoints(const PointCloud& cloud) {
  std::vector<Eigen::Vector3f> points;
  const std::uint32_t stride = cloud.organized() ? 2 : 1;
  const std::uint32_t width = cloud.organized() ? cloud.width : 1;
  const std::size_t rows = cloud.organized() ? cloud.height : cloud.size();
  points.reserve(cloud.size() / (stride * stride));
  for (std::size_t v = 0; v < rows; v += stride) {
    for (std::uint32_t u = 0; u < width; u += stride) {
      const Eigen::Vector3f& p = cloud.points[v * width + u];
      if (p.allFinite()) points.push_back(p);
    }
  }
  return points;
}

Result<PlanResult> PlanAntipodalOnObjects(const PointCloud& cloud, const TabletopRequest& request,
                                          const TabletopPlannerConfig& config,
                                          const AntipodalSamplerConfig& antipodal,
                                          const TabletopAutoConfig* completion,
                                          const StopToken& stop) {
  TabletopRequest segmentation = request;
  segmentation.keep_object_points = true;
  Result<PlanResult> segmented = TabletopPlanner(config).Plan(cloud, segmentation, stop);
  if (!segmented.ok()) return segmented.error();
  PlanResult plan = std::move(segmented).value();
  plan.grasps.clear();
  StageClock clock(plan.timings);
  // Each object's surface: what was seen, and with `completion` what one view cannot see.
  std::vector<std::vector<Eigen::Vector3f>> surfaces = plan.object_points;
  AntipodalSamplerConfig sampler = antipodal;
  if (completion != nullptr) {
    sampler.approach_distance_m = completion->approach_distance_m;
    sampler.widest_clear_opening = completion->widest_clear_opening;
    if (plan.support_plane) {
      const FreeSpaceMap free_space(ViewPoints(cloud), request.sensor_origin_F);
      for (std::vector<Eigen::Vector3f>& surface : surfaces) {
        const ExtrudedSurface hidden =
            ExtrudeToSupport(surface, *plan.support_plane, free_space, completion->completion);
        surface.insert(surface.end(), hidden.hypothesised_F.begin(), hidden.hypothesised_F.end());
      }
      clock.Lap("completion");
    }
  }
  std::vector<Eigen::Vector3f> all;
  for (const auto& points : surfaces) all.insert(all.end(), points.begin(), points.end());
  const PointCloud obstacles = PointCloud::Unorganized(std::move(all), cloud.frame_id);
  for (std::size_t k = 0; k < plan.objects.size(); ++k) {
    DetectedObject& object = plan.objects[k];
    if (request.target_object_id && object.id != *request.target_object_id) continue;
    const PointCloud points = PointCloud::Unorganized(std::move(surfaces[k]), cloud.frame_id);
    AntipodalRequest grasp_request;
    grasp_request.object = &points;
    grasp_request.scene = &obstacles;
    grasp_request.support_plane_F = plan.support_plane;
    grasp_request.gripper = request.gripper;
    grasp_request.sensor_origin_F = request.sensor_origin_F;
    grasp_request.object_id = object.id;
    Result<AntipodalResult> grasps = SampleAntipodalGrasps(grasp_request, sampler, stop);
    if (!grasps.ok()) return grasps.error();
    object.no_grasp_reason = grasps->grasps.empty() ? grasps->reason : "";
    for (Grasp& g : grasps->grasps) plan.grasps.push_back(std::move(g));
  }
  RankGrasps(plan.grasps, request.max_grasps);
  clock.Lap("antipodal");
  plan.reason = plan.grasps.empty()
                    ? (plan.objects.empty() ? plan.reason : "no antipodal grasp fits the gripper")
                    : "";
  return plan;
}

}  // namespace

Result<PlanResult> PlanTabletopAntipodal(const PointCloud& cloud, const TabletopRequest& request,
                                         const TabletopPlannerConfig& config,
                                         const AntipodalSamplerConfig& antipodal,
                                         const StopToken& stop) {
  return PlanAntipodalOnObjects(cloud, request, config, antipodal, nullptr, stop);
}

Result<PlanResult> PlanTabletopAuto(const PointCloud& cloud, const TabletopRequest& request,
                                    const TabletopPlannerConfig& config,
                                    const AntipodalSamplerConfig& antipodal,
                                    const TabletopAutoConfig& auto_config, const StopToken& stop) {
  return PlanAntipodalOnObjects(cloud, request, config, antipodal, &auto_config, stop);
}

}  // namespace graspd

#include <utility>
#include <vector>

#include "core/grasp/rank_grasps.h"
#include "core/pipelines/tabletop/tabletop_pipeline.h"

namespace graspd {

Result<PlanResult> PlanTabletopAntipodal(const PointCloud& cloud, const TabletopRequest& request,
                                         const TabletopPlannerConfig& config,
                                         const AntipodalSamplerConfig& antipodal,
                                         const StopToken& stop) {
  TabletopRequest segmentation = request;
  segmentation.keep_object_points = true;
  Result<PlanResult> segmented = TabletopPlanner(config).Plan(cloud, segmentation, stop);
  if (!segmented.ok()) return segmented.error();
  PlanResult plan = std::move(segmented).value();
  plan.grasps.clear();
  StageClock clock(plan.timings);
  std::vector<Eigen::Vector3f> all;
  for (const auto& points : plan.object_points) all.insert(all.end(), points.begin(), points.end());
  const PointCloud obstacles = PointCloud::Unorganized(std::move(all), cloud.frame_id);
  for (std::size_t k = 0; k < plan.objects.size(); ++k) {
    DetectedObject& object = plan.objects[k];
    if (request.target_object_id && object.id != *request.target_object_id) continue;
    const PointCloud points = PointCloud::Unorganized(plan.object_points[k], cloud.frame_id);
    AntipodalRequest grasp_request;
    grasp_request.object = &points;
    grasp_request.scene = &obstacles;
    grasp_request.support_plane_F = plan.support_plane;
    grasp_request.gripper = request.gripper;
    grasp_request.sensor_origin_F = request.sensor_origin_F;
    grasp_request.object_id = object.id;
    Result<AntipodalResult> grasps = SampleAntipodalGrasps(grasp_request, antipodal, stop);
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

}  // namespace graspd

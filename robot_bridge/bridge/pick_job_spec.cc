#include "robot_bridge/bridge/pick_job_spec.h"

#include <cmath>
#include <string>

#include "proto/convert/pose_conversion.h"
#include "robot_bridge/motion/motion_limits.h"

namespace graspd::bridge {

Result<PickJobSpec> ToPickJobSpec(const v1::PickJob& job, const CellConfig& cell) {
  PickJobSpec spec;
  if (job.grasps().empty()) return InvalidArgument("job.grasps", "the job has no grasps");
  for (int i = 0; i < job.grasps_size(); ++i) {
    const v1::Grasp& g = job.grasps(i);
    const std::string field = "job.grasps[" + std::to_string(i) + "]";
    Result<Pose> X_WG = FromProtoPose(g.pose(), field + ".pose");
    if (!X_WG.ok()) return X_WG.error();
    if (MaybeError e = CheckPose(*X_WG, field + ".pose")) return *e;
    if (!std::isfinite(g.opening_m()) || g.opening_m() < 0.0) {
      return InvalidArgument(field + ".opening_m", "must be a finite width >= 0");
    }
    Grasp& grasp = spec.grasps_W.emplace_back();
    grasp.X_FG = *X_WG;
    grasp.opening_m = g.opening_m();
    grasp.force_n = g.force_n();
    grasp.score = g.score();
    grasp.object_id = g.object_id();
    grasp.planner = g.planner();
  }
  if (job.has_object_box()) {
    // The held object's box: checked with the tool from the grasp to the place.
    Result<Pose> X_WB = FromProtoPose(job.object_box().pose(), "job.object_box.pose");
    if (!X_WB.ok()) return X_WB.error();
    if (MaybeError e = CheckPose(*X_WB, "job.object_box.pose")) return *e;
    const v1::Vector3& size = job.object_box().size_m();
    const Eigen::Vector3d size_m(size.x(), size.y(), size.z());
    if (!size_m.allFinite() || (size_m.array() < 0).any() || (size_m.array() > 2.0).any()) {
      return InvalidArgument("job.object_box.size_m", "sizes must be in [0, 2] m");
    }
    spec.object_box_W = OrientedBox{*X_WB, size_m};
    spec.object_box_id = job.grasps(0).object_id();  // graspd sends the first grasp's object
  }
  if (job.has_place_pose()) {
    Result<Pose> place = FromProtoPose(job.place_pose(), "job.place_pose");
    if (!place.ok()) return place.error();
    if (MaybeError e = CheckPose(*place, "job.place_pose")) return *e;
    spec.place_W = *place;
  }
  spec.speed_scale = job.speed_scale() == 0.0 ? cell.default_speed_scale : job.speed_scale();
  if (MaybeError e = CheckSpeedRequest(spec.speed_scale, "job.speed_scale")) return *e;
  spec.lift_m = job.lift_m() == 0.0 ? cell.lift_m : job.lift_m();
  // Written as a negated range so that NaN is refused too.
  if (!(spec.lift_m >= 0.0 && spec.lift_m <= 1.0)) {
    return InvalidArgument("job.lift_m", "must be in [0, 1] m (0 = the cell's lift_m)");
  }
  spec.pregrasp_m = cell.pregrasp_m;
  return spec;
}

}  // namespace graspd::bridge

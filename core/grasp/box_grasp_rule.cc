#include "core/grasp/box_grasp_rule.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/grasp/rank_grasps.h"

namespace graspd {
namespace {

// Grasp frame from approach z and closing x (made orthogonal to z).
Pose GraspFrame(const Eigen::Vector3d& origin, const Eigen::Vector3d& approach,
                const Eigen::Vector3d& closing) {
  const Eigen::Vector3d z = approach.normalized();
  const Eigen::Vector3d x = (closing - closing.dot(z) * z).normalized();
  Pose X;
  X.linear().col(0) = x;
  X.linear().col(1) = z.cross(x);
  X.linear().col(2) = z;
  X.translation() = origin;
  return X;
}

std::string Centimetres(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f cm", m * 100.0);
  return buf;
}

}  // namespace

BoxGraspResult PlanBoxGrasps(const BoxGraspInput& in, const Gripper& gripper) {
  const Eigen::Matrix3d R = in.box.X_FB.linear();
  const Eigen::Vector3d& size = in.box.size_m;
  const bool from_top = size.z() < size.x() && size.z() < size.y();
  const Eigen::Vector3d up = in.up_F.normalized();

  // Horizontal direction from the sensor to the object (falls back to the
  // box's x axis when the sensor looks straight down on it).
  Eigen::Vector3d view = in.centroid_F - in.sensor_origin_F;
  view -= view.dot(up) * up;
  if (view.norm() < 1e-6) view = R.col(0);
  view.normalize();

  struct Candidate {
    int closing_axis;  // 0 or 1: the box axis the jaws close along
    double extent;
  };
  Candidate candidates[2] = {{0, size.x()}, {1, size.y()}};
  if (candidates[1].extent < candidates[0].extent) std::swap(candidates[0], candidates[1]);

  BoxGraspResult result;
  for (const Candidate& c : candidates) {
    const double opening = c.extent + gripper.opening_margin_m;
    if (opening > gripper.max_opening_m) continue;
    const Eigen::Vector3d closing = R.col(c.closing_axis);
    Eigen::Vector3d approach;
    if (from_top) {
      approach = -up;
    } else {
      // Come in along the other horizontal box axis, from the side facing the sensor.
      approach = R.col(1 - c.closing_axis);
      if (approach.dot(view) < 0) approach = -approach;
    }
    Grasp g;
    g.X_FG = GraspFrame(in.centroid_F, approach, closing);
    g.opening_m = std::max(opening, gripper.min_opening_m);
    g.force_n = gripper.max_force_n;
    g.approach = from_top ? ApproachKind::kTop : ApproachKind::kSide;
    g.object_id = in.object_id;
    g.planner = "box";
    // Room left in the stroke, and for side grasps how squarely the hand
    // faces the visible side (a hand reaching round the object scores less).
    const double room = 1.0 - opening / gripper.max_opening_m;
    const double facing = from_top ? 1.0 : std::abs(approach.dot(view));
    g.score = std::clamp(0.5 * room + 0.5 * facing, 0.0, 1.0);
    result.grasps.push_back(g);
  }
  RankGrasps(result.grasps);
  if (result.grasps.empty()) {
    result.no_grasp_reason = "object is " + Centimetres(candidates[0].extent) +
                             " across its narrowest side; with the " +
                             Centimetres(gripper.opening_margin_m) + " margin it exceeds the " +
                             "gripper's maximum opening of " + Centimetres(gripper.max_opening_m);
  }
  return result;
}

}  // namespace graspd

// PlanTabletopAuto on a hand-built single view of a box on a table: the sampler alone sees one
// side of the box and never its opposite face (issue 18); completed, it closes across the box.
#include <cmath>
#include <limits>
#include <optional>

#include <gtest/gtest.h>

#include "core/pipelines/tabletop/tabletop_pipeline.h"

namespace graspd {
namespace {

// A 9 x 7 x 3 cm box on the table z = 0 of frame W, turned 20 degrees about z.
struct BoxScene {
  Eigen::Vector3d half{0.045, 0.035, 0.015};
  Eigen::Matrix3d R_WB = Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Vector3d p_WB{0.01, 0.02, 0.015};
  Eigen::Vector3d camera_W{0.05, -0.42, 0.45};
};

// Ray parameter of the first hit with the box (slab method), if any.
std::optional<double> HitBox(const BoxScene& s, const Eigen::Vector3d& o_W,
                             const Eigen::Vector3d& d_W) {
  const Eigen::Vector3d o = s.R_WB.transpose() * (o_W - s.p_WB);
  const Eigen::Vector3d d = s.R_WB.transpose() * d_W;
  double t0 = 0, t1 = std::numeric_limits<double>::max();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (std::abs(o[i]) > s.half[i]) return std::nullopt;
      continue;
    }
    double a = (-s.half[i] - o[i]) / d[i], b = (s.half[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t0 > t1) return std::nullopt;
  return t0;
}

// An organized 320x240 view (fx = fy = 270 px) of the scene, points in W.
PointCloud Render(const BoxScene& s) {
  const Eigen::Vector3d forward = (Eigen::Vector3d(0, 0, 0.01) - s.camera_W).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  PointCloud cloud;
  cloud.width = 320;
  cloud.height = 240;
  for (int v = 0; v < 240; ++v) {
    for (int u = 0; u < 320; ++u) {
      const Eigen::Vector3d d =
          (forward + (u - 160.0) / 270.0 * right + (v - 120.0) / 270.0 * down).normalized();
      double t = -s.camera_W.z() / d.z();  // the table
      if (const std::optional<double> box = HitBox(s, s.camera_W, d); box && *box < t) t = *box;
      cloud.points.push_back((s.camera_W + t * d).cast<float>());
    }
  }
  return cloud;
}

TabletopRequest RequestFor(const BoxScene& s) {
  TabletopRequest request;
  request.gravity_F = Eigen::Vector3d(0, 0, -1);
  request.sensor_origin_F = s.camera_W;
  AxisAlignedBox workspace;
  workspace.min_m = Eigen::Vector3d(-0.3, -0.3, -0.05);
  workspace.max_m = Eigen::Vector3d(0.3, 0.3, 0.3);
  request.workspace = workspace;
  return request;
}

TEST(TabletopAutoTest, ClosesAcrossABoxWhoseOppositeFacesOneViewCannotSee) {
  const BoxScene scene;
  const PointCloud cloud = Render(scene);
  const TabletopRequest request = RequestFor(scene);
  // The fault: on what the view shows, no hand is antipodal.
  const Result<PlanResult> seen = PlanTabletopAntipodal(cloud, request, {}, {});
  ASSERT_TRUE(seen.ok()) << seen.error().ToString();
  ASSERT_EQ(seen->objects.size(), 1u);
  EXPECT_TRUE(seen->grasps.empty()) << "the uncompleted view already has a grasp";

  const Result<PlanResult> completed = PlanTabletopAuto(cloud, request, {}, {});
  ASSERT_TRUE(completed.ok()) << completed.error().ToString();
  ASSERT_EQ(completed->objects.size(), 1u);
  ASSERT_FALSE(completed->grasps.empty()) << completed->objects[0].no_grasp_reason;
  const Grasp& best = completed->grasps.front();
  // Closing along one of the box's horizontal axes, across the whole box, centred on it.
  const Eigen::Vector3d x_W = best.X_FG.linear().col(0);
  const Eigen::Vector3d x_B = scene.R_WB.transpose() * x_W;
  const int axis = std::abs(x_B.x()) > std::abs(x_B.y()) ? 0 : 1;
  EXPECT_GT(std::abs(x_B[axis]), std::cos(15.0 * M_PI / 180.0));
  EXPECT_GE(best.opening_m, 2 * scene.half[axis]);
  const Eigen::Vector3d p_B = scene.R_WB.transpose() * (best.X_FG.translation() - scene.p_WB);
  EXPECT_LT(std::abs(p_B[1 - axis]), scene.half[1 - axis]);
  // Fingertips between the table (with the sampler's clearance) and the box's top.
  EXPECT_GT(best.X_FG.translation().z(), 0.005);
  EXPECT_LT(best.X_FG.translation().z(), 2 * scene.half.z());
  // The completion shows in the timings.
  bool completion = false;
  for (const StageTiming& t : completed->timings) completion |= t.stage == "completion";
  EXPECT_TRUE(completion);
}

}  // namespace
}  // namespace graspd

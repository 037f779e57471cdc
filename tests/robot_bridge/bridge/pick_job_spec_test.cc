#include "robot_bridge/bridge/pick_job_spec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace graspd::bridge {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

v1::Pose ProtoPose(double x, double y, double z, double qw = 1.0) {
  v1::Pose p;
  p.mutable_position()->set_x(x);
  p.mutable_position()->set_y(y);
  p.mutable_position()->set_z(z);
  p.mutable_orientation()->set_w(qw);
  return p;
}

v1::PickJob TwoGraspJob() {
  v1::PickJob job;
  job.set_job_id("j1");
  for (double x : {0.4, 0.5}) {
    v1::Grasp* g = job.add_grasps();
    *g->mutable_pose() = ProtoPose(x, 0.1, 0.05);
    g->set_opening_m(0.06);
    g->set_force_n(40);
  }
  return job;
}

CellConfig Cell() {
  CellConfig cell;
  cell.default_speed_scale = 0.3;
  cell.lift_m = 0.12;
  cell.pregrasp_m = 0.07;
  return cell;
}

std::string FieldOf(const Result<PickJobSpec>& r) { return r.ok() ? "" : r.error().field; }

TEST(PickJobSpecTest, ZerosTakeTheCellDefaultsAndGraspsKeepTheirOrder) {
  Result<PickJobSpec> spec = ToPickJobSpec(TwoGraspJob(), Cell());
  ASSERT_TRUE(spec.ok()) << spec.error().ToString();
  ASSERT_EQ(spec->grasps_W.size(), 2u);
  EXPECT_DOUBLE_EQ(spec->grasps_W[0].X_FG.translation().x(), 0.4);
  EXPECT_DOUBLE_EQ(spec->grasps_W[1].X_FG.translation().x(), 0.5);
  EXPECT_DOUBLE_EQ(spec->grasps_W[0].opening_m, 0.06);
  EXPECT_DOUBLE_EQ(spec->speed_scale, 0.3);
  EXPECT_DOUBLE_EQ(spec->lift_m, 0.12);
  EXPECT_DOUBLE_EQ(spec->pregrasp_m, 0.07);
  EXPECT_FALSE(spec->place_W.has_value());
}

TEST(PickJobSpecTest, GivenValuesAndThePlacePoseAreKept) {
  v1::PickJob job = TwoGraspJob();
  job.set_speed_scale(0.8);
  job.set_lift_m(0.2);
  *job.mutable_place_pose() = ProtoPose(0.0, 0.3, 0.1);
  Result<PickJobSpec> spec = ToPickJobSpec(job, Cell());
  ASSERT_TRUE(spec.ok()) << spec.error().ToString();
  EXPECT_DOUBLE_EQ(spec->speed_scale, 0.8);
  EXPECT_DOUBLE_EQ(spec->lift_m, 0.2);
  ASSERT_TRUE(spec->place_W.has_value());
  EXPECT_DOUBLE_EQ(spec->place_W->translation().y(), 0.3);
}

TEST(PickJobSpecTest, BadValuesNameTheirField) {
  EXPECT_EQ(FieldOf(ToPickJobSpec(v1::PickJob{}, Cell())), "job.grasps");

  v1::PickJob nan_pose = TwoGraspJob();
  nan_pose.mutable_grasps(1)->mutable_pose()->mutable_position()->set_z(kNaN);
  EXPECT_EQ(FieldOf(ToPickJobSpec(nan_pose, Cell())).rfind("job.grasps[1].pose", 0), 0u);

  v1::PickJob scaled_quaternion = TwoGraspJob();
  scaled_quaternion.mutable_grasps(0)->mutable_pose()->mutable_orientation()->set_w(2.0);
  EXPECT_EQ(FieldOf(ToPickJobSpec(scaled_quaternion, Cell())), "job.grasps[0].pose.orientation");

  v1::PickJob negative_opening = TwoGraspJob();
  negative_opening.mutable_grasps(0)->set_opening_m(-0.01);
  EXPECT_EQ(FieldOf(ToPickJobSpec(negative_opening, Cell())), "job.grasps[0].opening_m");

  v1::PickJob nan_place = TwoGraspJob();
  *nan_place.mutable_place_pose() = ProtoPose(kNaN, 0, 0);
  EXPECT_EQ(FieldOf(ToPickJobSpec(nan_place, Cell())).rfind("job.place_pose", 0), 0u);

  for (double speed : {1.5, -0.1, kNaN}) {
    v1::PickJob job = TwoGraspJob();
    job.set_speed_scale(speed);
    EXPECT_EQ(FieldOf(ToPickJobSpec(job, Cell())), "job.speed_scale") << speed;
  }
  for (double lift : {1.5, -0.1, kNaN, std::numeric_limits<double>::infinity()}) {
    v1::PickJob job = TwoGraspJob();
    job.set_lift_m(lift);
    EXPECT_EQ(FieldOf(ToPickJobSpec(job, Cell())), "job.lift_m") << lift;
  }
}

}  // namespace
}  // namespace graspd::bridge

// JointPoses on the hand-made skeleton (answers worked out by hand in
// bvh_test_util.h) and RootPoses on ManipNet's cup track.
#include <cmath>

#include <gtest/gtest.h>

#include "core/mocap/bvh.h"
#include "tests/core/mocap/bvh_test_util.h"

namespace graspd {
namespace {

BvhMotion TwoJoint() {
  Result<BvhMotion> r = ReadBvh(testing::kTwoJointBvh);
  EXPECT_TRUE(r.ok()) << r.error().ToString();
  return r.ok() ? *r : BvhMotion{};
}

void ExpectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected) {
  EXPECT_LT((actual - expected).norm(), 1e-12)
      << actual.transpose() << " vs " << expected.transpose();
}

TEST(BvhKinematicsTest, RestFrameAddsOffsets) {
  const std::vector<Pose> X_WJ = JointPoses(TwoJoint(), 0);
  ASSERT_EQ(X_WJ.size(), 2u);
  ExpectNear(X_WJ[0].translation(), {1, 2, 3});
  ExpectNear(X_WJ[1].translation(), {1, 4, 3});
  EXPECT_TRUE(X_WJ[1].linear().isIdentity(1e-12));
}

TEST(BvhKinematicsTest, TranslationAndRotationsCompose) {
  const std::vector<Pose> X_WJ = JointPoses(TwoJoint(), 1);
  ExpectNear(X_WJ[0].translation(), {11, 2, 3});
  // Rz(90) turns b's offset (0, 2, 0) to (-2, 0, 0).
  ExpectNear(X_WJ[1].translation(), {9, 2, 3});
  // b's End Site (0, 0, 1) under Rz(90) Rx(90) points along +x.
  ExpectNear(X_WJ[1] * Eigen::Vector3d(0, 0, 1), {10, 2, 3});
}

TEST(BvhKinematicsTest, RotationChannelsApplyInListedOrder) {
  // Zrotation then Xrotation: R = Rz(90) Rx(90), so (0, 2, 0) -> (0, 0, 2);
  // the reverse order would give (-2, 0, 0).
  const std::vector<Pose> X_WJ = JointPoses(TwoJoint(), 2);
  ExpectNear(X_WJ[1].translation(), {1, 2, 5});
}

TEST(BvhKinematicsTest, UnitScaleAppliesToLengthsOnly) {
  const std::vector<Pose> X_WJ = JointPoses(TwoJoint(), 1, 0.01);
  ExpectNear(X_WJ[1].translation(), {0.09, 0.02, 0.03});
  const std::vector<Pose> unscaled = JointPoses(TwoJoint(), 1);
  EXPECT_TRUE(X_WJ[1].linear().isApprox(unscaled[1].linear()));
}

TEST(BvhKinematicsTest, RootPosesFollowTheRootOnly) {
  const std::vector<Pose> X_WR = RootPoses(TwoJoint(), 2.0);
  ASSERT_EQ(X_WR.size(), 3u);
  ExpectNear(X_WR[1].translation(), {22, 4, 6});
  EXPECT_TRUE(X_WR[1].linear().isApprox(JointPoses(TwoJoint(), 1)[0].linear()));
}

TEST(BvhKinematicsTest, CupTrackIsRigidAndSmooth) {
  const auto path = testing::ManipNet("cup1.bvh");
  GRASPD_REQUIRE_DATA(path);
  const Result<BvhMotion> cup = ReadBvh(testing::ReadFileBytes(path), "cup1.bvh");
  ASSERT_TRUE(cup.ok()) << cup.error().ToString();
  const std::vector<Pose> X_WO = RootPoses(*cup, 0.1);  // decimetres
  ASSERT_EQ(X_WO.size(), 4000u);
  // Frame 0 from the file: 1.137328 3.518722 2.831842 -24.467830 -0.819305 1.091572
  // (Y X Z rotation order).
  ExpectNear(X_WO[0].translation() * 10, {1.137328, 3.518722, 2.831842});
  const double d = M_PI / 180;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(-24.467830 * d, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(-0.819305 * d, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(1.091572 * d, Eigen::Vector3d::UnitZ()))
                                .matrix();
  EXPECT_TRUE(X_WO[0].linear().isApprox(R, 1e-12));
  double max_step_m = 0, max_turn_deg = 0;
  for (std::size_t k = 1; k < X_WO.size(); ++k) {
    EXPECT_TRUE(X_WO[k].linear().isUnitary(1e-9));
    max_step_m = std::max(max_step_m, (X_WO[k].translation() - X_WO[k - 1].translation()).norm());
    max_turn_deg = std::max(
        max_turn_deg,
        Eigen::AngleAxisd(X_WO[k - 1].linear().transpose() * X_WO[k].linear()).angle() / d);
  }
  // A cup moved by hand at 120 Hz: well under 2 cm and 10 degrees a frame.
  EXPECT_LT(max_step_m, 0.02);
  EXPECT_LT(max_turn_deg, 10.0);
}

}  // namespace
}  // namespace graspd

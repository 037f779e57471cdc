// FingertipPositions: End Sites when present (Leap Motion), extrapolation
// when zero (ManipNet, checked against the joints' own FK and the cup's
// track), default chains by name, and bad options.
#include <cmath>

#include <gtest/gtest.h>

#include "core/mocap/bvh.h"
#include "tests/core/mocap/bvh_test_util.h"

namespace graspd {
namespace {

Result<BvhMotion> Read(const std::filesystem::path& path) {
  return ReadBvh(testing::ReadFileBytes(path), path.filename().string());
}

std::size_t JointIndex(const BvhMotion& m, const std::string& name) {
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    if (m.joints[j].name == name) return j;
  }
  ADD_FAILURE() << "no joint " << name;
  return 0;
}

TEST(BvhFingertipsTest, DefaultChainsFoundByNameInBothFamilies) {
  GRASPD_REQUIRE_DATA(testing::LeapBvh("test.bvh"));
  GRASPD_REQUIRE_DATA(testing::ManipNet("rightHand.bvh"));
  EXPECT_EQ(DefaultFingerTipJoints(*Read(testing::LeapBvh("test.bvh"))),
            (std::vector<std::string>{"rThumb3", "rIndex3", "rMid3"}));
  EXPECT_EQ(DefaultFingerTipJoints(*Read(testing::ManipNet("rightHand.bvh"))),
            (std::vector<std::string>{"THUMB_IP_FE", "INDEX_DIP_FE", "MIDDLE_DIP_FE"}));
  EXPECT_TRUE(DefaultFingerTipJoints(*Read(testing::ManipNet("cup1.bvh"))).empty());
}

TEST(BvhFingertipsTest, HandMadeEndSiteExtrapolationAndRootFrame) {
  const BvhMotion m = *ReadBvh(testing::kTwoJointBvh);
  FingertipOptions options;
  options.tip_joints = {"b"};
  options.metres_per_unit = 0.01;
  const Result<FingertipTrack> tips = FingertipPositions(m, options);
  ASSERT_TRUE(tips.ok()) << tips.error().ToString();
  ASSERT_EQ(tips->positions.size(), 3u);
  EXPECT_TRUE(tips->positions[0][0].isApprox(Eigen::Vector3d(0.01, 0.04, 0.04)));
  EXPECT_TRUE(tips->positions[1][0].isApprox(Eigen::Vector3d(0.10, 0.02, 0.03)));
  EXPECT_DOUBLE_EQ(tips->frame_time_s, 0.5);

  options.relative_to_root = true;
  const Result<FingertipTrack> in_root = FingertipPositions(m, options);
  ASSERT_TRUE(in_root.ok());
  EXPECT_LT((in_root->positions[1][0] - Eigen::Vector3d(0, 0.01, 0)).norm(), 1e-12);

  // Without an End Site the tip continues b's bone: half of (0, 2, 0) beyond b.
  BvhMotion no_site = m;
  no_site.joints[1].end_site = Eigen::Vector3d::Zero();
  options = FingertipOptions{{"b"}, 0.5, 1.0, false};
  const Result<FingertipTrack> extrapolated = FingertipPositions(no_site, options);
  ASSERT_TRUE(extrapolated.ok());
  EXPECT_TRUE(extrapolated->positions[0][0].isApprox(Eigen::Vector3d(1, 5, 3)));
}

TEST(BvhFingertipsTest, LeapMotionUsesEndSites) {
  const auto path = testing::LeapBvh("fingers-ok.bvh");
  GRASPD_REQUIRE_DATA(path);
  const Result<BvhMotion> m = Read(path);
  ASSERT_TRUE(m.ok()) << m.error().ToString();
  FingertipOptions options;
  options.metres_per_unit = 0.001;
  options.extrapolation_fraction = 0;  // would put tips on the joints if used
  const Result<FingertipTrack> tips = FingertipPositions(*m, options);
  ASSERT_TRUE(tips.ok()) << tips.error().ToString();
  ASSERT_EQ(tips->tip_joints.size(), 3u);
  ASSERT_EQ(tips->positions.size(), m->num_frames);
  for (std::size_t k = 0; k < m->num_frames; k += 17) {
    const std::vector<Pose> X_WJ = JointPoses(*m, k, 0.001);
    for (std::size_t i = 0; i < 3; ++i) {
      const BvhJoint& joint = m->joints[JointIndex(*m, tips->tip_joints[i])];
      const Pose& X_WT = X_WJ[JointIndex(*m, tips->tip_joints[i])];
      EXPECT_LT((tips->positions[k][i] - X_WT * (*joint.end_site * 0.001)).norm(), 1e-12);
      EXPECT_NEAR((tips->positions[k][i] - X_WT.translation()).norm(),
                  joint.end_site->norm() * 0.001, 1e-12);
    }
  }
}

TEST(BvhFingertipsTest, ManipNetTipsAreExtrapolatedNearTheCup) {
  GRASPD_REQUIRE_DATA(testing::ManipNet("rightHand.bvh"));
  GRASPD_REQUIRE_DATA(testing::ManipNet("cup1.bvh"));
  const Result<BvhMotion> hand = Read(testing::ManipNet("rightHand.bvh"));
  const Result<BvhMotion> cup = Read(testing::ManipNet("cup1.bvh"));
  ASSERT_TRUE(hand.ok() && cup.ok());
  FingertipOptions options;
  options.metres_per_unit = 0.1;
  const Result<FingertipTrack> tips = FingertipPositions(*hand, options);
  ASSERT_TRUE(tips.ok()) << tips.error().ToString();
  const std::vector<Pose> X_WO = RootPoses(*cup, 0.1);
  double min_to_cup_m = 1e9;
  std::size_t large_steps = 0;
  for (std::size_t k = 0; k < hand->num_frames; ++k) {
    const std::vector<Pose> X_WJ = JointPoses(*hand, k, 0.1);
    for (std::size_t i = 0; i < 3; ++i) {
      const std::size_t j = JointIndex(*hand, tips->tip_joints[i]);
      const std::size_t parent = static_cast<std::size_t>(hand->joints[j].parent);
      const Eigen::Vector3d& tip = tips->positions[k][i];
      const Eigen::Vector3d& joint = X_WJ[j].translation();
      // Beyond the last joint, by a distal phalanx: 1 to 4 cm.
      const double reach = (tip - joint).norm();
      EXPECT_GT(reach, 0.01);
      EXPECT_LT(reach, 0.04);
      // Further from the finger's previous joint than the last joint is.
      EXPECT_GT((tip - X_WJ[parent].translation()).norm(),
                (joint - X_WJ[parent].translation()).norm());
      if (k > 0) {
        const double step = (tip - tips->positions[k - 1][i]).norm();
        EXPECT_LT(step, 0.05) << k;
        if (step > 0.02) ++large_steps;
      }
      min_to_cup_m = std::min(min_to_cup_m, (tip - X_WO[k].translation()).norm());
    }
  }
  // 120 Hz: a tip moves under 2 cm a frame, but for the odd tracking glitch
  // (the wrist turns 24 degrees for one frame at frame 13 of rightHand.bvh).
  EXPECT_LE(large_steps, 3 * hand->num_frames / 1000);
  // The hand picks the cup up: some tip comes within 10 cm of its origin.
  EXPECT_LT(min_to_cup_m, 0.10);
}

TEST(BvhFingertipsTest, BadOptionsNameTheField) {
  const BvhMotion m = *ReadBvh(testing::kTwoJointBvh);
  const auto field_of = [&](const FingertipOptions& o) {
    const Result<FingertipTrack> r = FingertipPositions(m, o);
    EXPECT_FALSE(r.ok());
    return r.ok() ? std::string("ok") : r.error().field;
  };
  EXPECT_EQ(field_of({{"b", "nope"}, 0.5, 1, false}), "fingertip_options.tip_joints[1]");
  EXPECT_EQ(field_of({{}, 0.5, 1, false}), "fingertip_options.tip_joints");  // no finger names
  EXPECT_EQ(field_of({{"b"}, -1, 1, false}), "fingertip_options.extrapolation_fraction");
  EXPECT_EQ(field_of({{"b"}, 0.5, 0, false}), "fingertip_options.metres_per_unit");
  BvhMotion broken = m;
  broken.values.pop_back();
  const Result<FingertipTrack> r = FingertipPositions(broken, {{"b"}, 0.5, 1, false});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().field, "motion");
}

}  // namespace
}  // namespace graspd

// The clutter-removal round with hand-written planners: one that reads the rendered frame, one
// that never finds a grasp, one whose grasps close on air.
#include "sim/protocol/clutter_removal.h"

#include <gtest/gtest.h>

#include <numbers>

#include <Eigen/Eigenvalues>

#include "tests/sim/support/box_object.h"

namespace graspd::sim {
namespace {

// A top grasp over the highest returns of the frame: back-projects the depth image to the world,
// takes the points within 3 cm of the top, closes across their narrower horizontal extent.
PlannerAnswer TopOfTheFrame(const PlannerInput& in) {
  const RenderedFrame& f = *in.frame;
  std::vector<Eigen::Vector3d> p_W;
  for (int v = 0; v < f.height_px; ++v) {
    for (int u = 0; u < f.width_px; ++u) {
      const float z = f.depth_m[static_cast<std::size_t>(v * f.width_px + u)];
      if (!std::isfinite(z)) continue;
      const Eigen::Vector3d p_C((u - in.camera.cx_px) * z / in.camera.fx_px,
                                (v - in.camera.cy_px) * z / in.camera.fy_px, z);
      const Eigen::Vector3d p = in.X_WC * p_C;
      if (p.z() > 0.005) p_W.push_back(p);
    }
  }
  PlannerAnswer answer;
  if (p_W.empty()) {
    answer.reason = "nothing above the table";
    return answer;
  }
  double top = 0;
  for (const auto& p : p_W) top = std::max(top, p.z());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  int n = 0;
  for (const auto& p : p_W) {
    if (p.z() > top - 0.01) {
      mean += p.head<2>();
      ++n;
    }
  }
  mean /= n;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : p_W) {
    if (p.z() > top - 0.01) cov += (p.head<2>() - mean) * (p.head<2>() - mean).transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d narrow = eig.eigenvectors().col(0);
  answer.has_grasp = true;
  answer.X_WG.linear().col(0) = Eigen::Vector3d(narrow.x(), narrow.y(), 0);
  answer.X_WG.linear().col(2) = -Eigen::Vector3d::UnitZ();
  answer.X_WG.linear().col(1) = answer.X_WG.linear().col(2).cross(answer.X_WG.linear().col(0));
  answer.X_WG.translation() = Eigen::Vector3d(mean.x(), mean.y(), std::max(top - 0.03, 0.012));
  answer.opening_m = 0.09;
  answer.score = 1.0;
  return answer;
}

class ClutterRemovalTest : public ::testing::Test {
 protected:
  ClutterRemovalTest() {
    objects_.push_back(testing::BoxObject(0.05, 0.07, 0.05, 0.15, "box_a"));
    objects_.push_back(testing::BoxObject(0.04, 0.09, 0.06, 0.25, "box_b"));
    config_.noise.ideal = true;
  }
  std::vector<ObjectModel> objects_;
  RoundConfig config_;
};

TEST_F(ClutterRemovalTest, AGoodPlannerClearsASingleObject) {
  config_.scene.kind = SceneKind::kSingle;
  for (std::uint64_t seed : {11u, 12u}) {
    const RoundResult r = RunClutterRemovalRound(config_, objects_, seed, TopOfTheFrame);
    EXPECT_EQ(r.placed.size(), 1u);
    EXPECT_EQ(r.end_reason, "table empty") << "seed " << seed;
    EXPECT_EQ(r.attempts, 1);
    EXPECT_EQ(r.successes, 1);
    EXPECT_EQ(r.removed, 1);
    ASSERT_EQ(r.records.size(), 1u);
    ASSERT_TRUE(r.records[0].execution.has_value());
    EXPECT_EQ(r.records[0].execution->outcome, GraspOutcome::kSuccess);
    EXPECT_FALSE(r.records[0].object.empty());
  }
}

TEST_F(ClutterRemovalTest, NoGraspEndsTheRoundWithoutAnAttempt) {
  const RoundResult r = RunClutterRemovalRound(config_, objects_, 3, [](const PlannerInput&) {
    PlannerAnswer a;
    a.reason = "no object";
    return a;
  });
  EXPECT_EQ(r.end_reason, "no grasp");
  EXPECT_EQ(r.attempts, 0);
  ASSERT_EQ(r.records.size(), 1u);
  EXPECT_EQ(r.records[0].answer.reason, "no object");
}

TEST_F(ClutterRemovalTest, TwoFailuresInARowEndTheRound) {
  config_.scene.kind = SceneKind::kPile;
  config_.scene.object_count = 3;
  const RoundResult r = RunClutterRemovalRound(config_, objects_, 4, [](const PlannerInput&) {
    PlannerAnswer a;  // a top grasp 40 cm above the table: closes on air
    a.has_grasp = true;
    a.X_WG.linear() =
        Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();
    a.X_WG.translation() = Eigen::Vector3d(0, 0, 0.4);
    a.opening_m = 0.08;
    return a;
  });
  EXPECT_EQ(r.end_reason, "2 failures in a row");
  EXPECT_EQ(r.attempts, 2);
  EXPECT_EQ(r.successes, 0);
  for (const auto& rec : r.records)
    EXPECT_EQ(rec.execution->outcome, GraspOutcome::kNothingBetweenFingers);
}

TEST_F(ClutterRemovalTest, TheSameSeedGivesTheSameRound) {
  config_.scene.kind = SceneKind::kPile;
  config_.scene.object_count = 3;
  config_.noise.ideal = false;  // the sensor noise is seeded too
  auto run = [&] { return RunClutterRemovalRound(config_, objects_, 21, TopOfTheFrame); };
  const RoundResult a = run(), b = run();
  ASSERT_EQ(a.records.size(), b.records.size());
  EXPECT_EQ(a.successes, b.successes);
  for (std::size_t i = 0; i < a.records.size(); ++i) {
    EXPECT_TRUE(a.records[i].answer.X_WG.isApprox(b.records[i].answer.X_WG, 0.0));
    EXPECT_EQ(a.records[i].object, b.records[i].object);
  }
}

}  // namespace
}  // namespace graspd::sim

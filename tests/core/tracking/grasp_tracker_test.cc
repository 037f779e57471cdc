#include "core/tracking/grasp_tracker.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace graspd {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFar = 0.6;
constexpr double kNear = 0.1;

Grasp TruthGrasp() {
  Grasp g;
  g.X_FG = Pose::Identity();
  g.X_FG.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(2.8, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  g.X_FG.translation() = Eigen::Vector3d(0.5, -0.1, 0.05);
  g.opening_m = 0.06;
  g.score = 0.8;
  g.planner = "ggcnn";
  return g;
}

double AngleDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180.0 / kPi;
}

// Angle between two grasps up to the jaw symmetry (pi about z).
double GraspAngleDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Matrix3d b_flipped = b * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ());
  return std::min(AngleDeg(a, b), AngleDeg(a, b_flipped));
}

// `truth` with position noise sigma_m and rotation noise sigma_deg (about a random axis).
Grasp Noisy(const Grasp& truth, std::mt19937& rng, double sigma_m, double sigma_deg) {
  std::normal_distribution<double> n(0.0, 1.0);
  Grasp g = truth;
  g.X_FG.translation() += sigma_m * Eigen::Vector3d(n(rng), n(rng), n(rng));
  const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  g.X_FG.linear() = g.X_FG.linear() *
                    Eigen::AngleAxisd(sigma_deg * kPi / 180.0 * n(rng), axis).toRotationMatrix();
  g.opening_m += 0.005 * n(rng);
  return g;
}

TrackUpdate AddOk(GraspTracker& tracker, std::optional<Grasp> grasp, double distance_m,
                  double time_s) {
  TrackedFrame frame;
  frame.best_grasp_W = std::move(grasp);
  frame.camera_to_table_m = distance_m;
  frame.time_s = time_s;
  Result<TrackUpdate> update = tracker.Add(frame);
  EXPECT_TRUE(update.ok()) << (update.ok() ? "" : update.error().ToString());
  return update.ok() ? *update : TrackUpdate{};
}

TEST(GraspTrackerTest, AverageOfNoisySightingsBeatsSingleSamples) {
  const Grasp truth = TruthGrasp();
  std::mt19937 rng(7);
  double single_position = 0.0, single_angle = 0.0, averaged_position = 0.0, averaged_angle = 0.0;
  constexpr int kTrials = 20;
  for (int trial = 0; trial < kTrials; ++trial) {
    GraspTracker tracker;
    TrackUpdate update;
    for (int i = 0; i < 10; ++i) {
      const Grasp sample = Noisy(truth, rng, 0.005, 4.0);
      single_position += (sample.X_FG.translation() - truth.X_FG.translation()).norm();
      single_angle += AngleDeg(sample.X_FG.linear(), truth.X_FG.linear());
      update = AddOk(tracker, sample, kFar, 0.1 * i);
    }
    ASSERT_EQ(update.state, TrackState::kTracking);
    ASSERT_TRUE(update.averaged_W.has_value());
    EXPECT_EQ(update.averaged_count, 10);
    averaged_position += (update.averaged_W->X_FG.translation() - truth.X_FG.translation()).norm();
    averaged_angle += AngleDeg(update.averaged_W->X_FG.linear(), truth.X_FG.linear());
    EXPECT_NEAR(update.averaged_W->opening_m, truth.opening_m, 0.004);
    EXPECT_EQ(update.averaged_W->planner, "ggcnn");
  }
  single_position /= 10.0 * kTrials;
  single_angle /= 10.0 * kTrials;
  averaged_position /= kTrials;
  averaged_angle /= kTrials;
  // Ten samples: the error of the mean is about 1/sqrt(10) of one sample's.
  EXPECT_LT(averaged_position, 0.5 * single_position);
  EXPECT_LT(averaged_angle, 0.5 * single_angle);
}

TEST(GraspTrackerTest, WindowIsTenFarAndTwentyNear) {
  GraspTracker tracker;
  std::mt19937 rng(3);
  TrackUpdate update;
  for (int i = 0; i < 25; ++i)
    update = AddOk(tracker, Noisy(TruthGrasp(), rng, 0.002, 1.0), kFar, i);
  EXPECT_EQ(update.window, 10);
  EXPECT_EQ(update.averaged_count, 10);
  update = AddOk(tracker, TruthGrasp(), kNear, 25);
  EXPECT_EQ(update.window, 20);
  EXPECT_EQ(update.averaged_count, 20);
  // Unknown distance counts as far.
  update = AddOk(tracker, TruthGrasp(), std::numeric_limits<double>::quiet_NaN(), 26);
  EXPECT_EQ(update.window, 10);
  EXPECT_EQ(update.averaged_count, 10);
  // Exactly at near_distance_m is not within it.
  update = AddOk(tracker, TruthGrasp(), 0.20, 27);
  EXPECT_EQ(update.window, 10);
}

TEST(GraspTrackerTest, AcquiringUntilEnoughSightings) {
  GraspTracker tracker;
  for (int i = 0; i < 4; ++i) {
    const TrackUpdate update = AddOk(tracker, TruthGrasp(), kFar, i);
    EXPECT_EQ(update.state, TrackState::kAcquiring);
    ASSERT_TRUE(update.averaged_W.has_value());  // an average as soon as something was seen
    EXPECT_EQ(update.averaged_count, i + 1);
  }
  EXPECT_EQ(AddOk(tracker, TruthGrasp(), kFar, 4).state, TrackState::kTracking);

  GraspTracker never_seen;
  TrackUpdate update;
  for (int i = 0; i < 10; ++i) {
    update = AddOk(never_seen, std::nullopt, kFar, i);
    EXPECT_FALSE(update.averaged_W.has_value());
    EXPECT_EQ(update.state, i < 9 ? TrackState::kAcquiring : TrackState::kLost) << i;
  }
  EXPECT_STREQ(TrackStateName(update.state), "lost");
}

TEST(GraspTrackerTest, LostWhenTheTargetDisappearsAndRecoversWithNewSightings) {
  GraspTracker tracker;
  double t = 0.0;
  for (int i = 0; i < 10; ++i) AddOk(tracker, TruthGrasp(), kFar, t++);
  // Five frames without the target leave 5 of 10: still tracking.
  TrackUpdate update;
  for (int i = 0; i < 5; ++i) update = AddOk(tracker, std::nullopt, kFar, t++);
  EXPECT_EQ(update.state, TrackState::kTracking);
  EXPECT_EQ(update.seen_in_window, 5);
  ASSERT_TRUE(update.averaged_W.has_value());
  // The sixth leaves 4 of 10: lost, no average.
  update = AddOk(tracker, std::nullopt, kFar, t++);
  EXPECT_EQ(update.state, TrackState::kLost);
  EXPECT_EQ(update.seen_in_window, 4);
  EXPECT_FALSE(update.averaged_W.has_value());

  // The target reappears 0.3 m away: lost until 5 of the last 10 frames saw it.
  Grasp moved = TruthGrasp();
  moved.X_FG.translation() += Eigen::Vector3d(0.3, 0.0, 0.0);
  for (int i = 0; i < 4; ++i) {
    update = AddOk(tracker, moved, kFar, t++);
    EXPECT_EQ(update.state, TrackState::kLost) << i;
  }
  update = AddOk(tracker, moved, kFar, t++);
  EXPECT_EQ(update.state, TrackState::kTracking);
  ASSERT_TRUE(update.averaged_W.has_value());
  EXPECT_EQ(update.averaged_count, 5);  // the sightings before the loss are forgotten
  EXPECT_NEAR((update.averaged_W->X_FG.translation() - moved.X_FG.translation()).norm(), 0.0,
              1e-12);
}

TEST(GraspTrackerTest, JawSymmetryFlipsOpposedSightings) {
  // Every other sighting is the same grasp turned by pi about its approach
  // axis; without the flip the rotations would average to nonsense.
  const Grasp truth = TruthGrasp();
  std::mt19937 rng(11);
  GraspTracker tracker;
  TrackUpdate update;
  Grasp sample;
  for (int i = 0; i < 10; ++i) {
    sample = Noisy(truth, rng, 0.0, 3.0);
    if (i % 2 == 1) {
      sample.X_FG.linear() = sample.X_FG.linear() *
                             Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    }
    update = AddOk(tracker, sample, kFar, i);
  }
  ASSERT_TRUE(update.averaged_W.has_value());
  const Eigen::Matrix3d R = update.averaged_W->X_FG.linear();
  EXPECT_LT(GraspAngleDeg(R, truth.X_FG.linear()), 2.5);
  // The approach axis is kept exactly (up to noise), not averaged with its flip.
  EXPECT_GT(R.col(2).dot(truth.X_FG.linear().col(2)), std::cos(3.0 * kPi / 180.0));
  // The result is a rotation.
  EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-9);
  // Its closing axis follows the latest sighting's.
  EXPECT_GT(R.col(0).dot(sample.X_FG.linear().col(0)), 0.9);
}

TEST(GraspTrackerTest, BadInputIsRejectedAndChangesNothing) {
  GraspTracker tracker;
  AddOk(tracker, TruthGrasp(), kFar, 1.0);

  TrackedFrame frame;
  frame.best_grasp_W = TruthGrasp();
  frame.time_s = 0.5;
  Result<TrackUpdate> update = tracker.Add(frame);
  ASSERT_FALSE(update.ok());
  EXPECT_EQ(update.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(update.error().field, "frame.time_s");

  frame.time_s = std::numeric_limits<double>::infinity();
  update = tracker.Add(frame);
  ASSERT_FALSE(update.ok());
  EXPECT_EQ(update.error().field, "frame.time_s");

  frame.time_s = 2.0;
  frame.best_grasp_W->X_FG.translation().y() = std::numeric_limits<double>::quiet_NaN();
  update = tracker.Add(frame);
  ASSERT_FALSE(update.ok());
  EXPECT_EQ(update.error().field, "frame.best_grasp");

  frame.best_grasp_W = TruthGrasp();
  frame.best_grasp_W->X_FG.linear() *= 2.0;  // not a rotation
  update = tracker.Add(frame);
  ASSERT_FALSE(update.ok());
  EXPECT_EQ(update.error().field, "frame.best_grasp");

  frame.best_grasp_W = TruthGrasp();
  frame.camera_to_table_m = -0.1;
  update = tracker.Add(frame);
  ASSERT_FALSE(update.ok());
  EXPECT_EQ(update.error().field, "frame.camera_to_table_m");

  // None of the rejected frames counted.
  const TrackUpdate next = AddOk(tracker, TruthGrasp(), kFar, 2.0);
  EXPECT_EQ(next.frames, 2u);
  EXPECT_EQ(next.averaged_count, 2);
}

TEST(GraspTrackerTest, InvalidConfigNamesTheMember) {
  GraspTrackerConfig config;
  config.min_seen = 11;
  MaybeError error = ValidateGraspTrackerConfig(config);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->field, "min_seen");

  GraspTracker tracker(config);
  TrackedFrame frame;
  const Result<TrackUpdate> update = tracker.Add(frame);
  ASSERT_FALSE(update.ok());
  EXPECT_EQ(update.error().field, "config.min_seen");

  config = {};
  config.near_window = 0;
  error = ValidateGraspTrackerConfig(config);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->field, "near_window");
  EXPECT_FALSE(ValidateGraspTrackerConfig(GraspTrackerConfig{}).has_value());
}

TEST(GraspTrackerTest, ResetStartsOver) {
  GraspTracker tracker;
  for (int i = 0; i < 6; ++i) AddOk(tracker, TruthGrasp(), kFar, 10.0 + i);
  tracker.Reset();
  const TrackUpdate update = AddOk(tracker, std::nullopt, kFar, 0.0);  // time may restart too
  EXPECT_EQ(update.frames, 1u);
  EXPECT_EQ(update.state, TrackState::kAcquiring);
  EXPECT_FALSE(update.averaged_W.has_value());
}

}  // namespace
}  // namespace graspd

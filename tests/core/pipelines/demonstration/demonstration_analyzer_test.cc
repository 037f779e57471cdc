#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/pipelines/demonstration/demonstration_analyzer.h"
#include "tests/core/demonstration/demonstration_test_util.h"

namespace graspd {
namespace {

using testing::SkewPose;

constexpr double kGraspRadius = 0.01;

// A 10 cm plane of points 1 mm apart, seen at a skew pose; a fingertip 5 mm
// above it at an offset that keeps every point clear of the r_g boundary.
struct PlaneScene {
  std::vector<Eigen::Vector3f> p_PM = testing::PlaneGrid(0.05f, 0.001f);
  Pose X_CP = SkewPose(0.6, {0.1, -0.05, 0.6});
  Eigen::Vector3d p_PF{0.0123, -0.0047, 0.005};
  Eigen::Vector3d p_CF() const { return X_CP * p_PF; }
  // Distance from each model point to the fingertip, computed in C.
  std::vector<double> DistancesInCamera() const {
    std::vector<double> d;
    for (const auto& p : p_PM) d.push_back((X_CP * p.cast<double>() - p_CF()).norm());
    return d;
  }
};

DemonstrationAnalyzer MakeAnalyzer(std::vector<DemonstrationPart> parts,
                                   DemonstrationConfig config = {}) {
  auto analyzer = DemonstrationAnalyzer::Create(std::move(parts), {"thumb"}, config);
  GRASPD_CHECK(analyzer.ok());
  return std::move(analyzer).value();
}

TEST(DemonstrationAnalyzerTest, FingertipAbovePlaneMarksExactlyThePointsWithinGraspRadius) {
  const PlaneScene scene;
  const double area = 0.1 * 0.1;
  DemonstrationAnalyzer analyzer = MakeAnalyzer({{"plate", scene.p_PM, area}});
  auto report = analyzer.AddFrame(0.0, {scene.X_CP}, std::vector{scene.p_CF()});
  ASSERT_TRUE(report.ok()) << report.error().ToString();
  const DemonstrationResult result = analyzer.Result();
  const std::vector<double> d = scene.DistancesInCamera();
  std::size_t inside = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    ASSERT_GT(std::abs(d[i] - kGraspRadius), 1e-6) << "test scene too close to the boundary";
    const bool expected = d[i] <= kGraspRadius;
    EXPECT_EQ(result.parts[0].grasp_count[i], expected ? 1.0f : 0.0f) << i;
    EXPECT_EQ(result.parts[0].grasp_equalized[i], expected ? 255 : 0) << i;
    inside += expected;
  }
  // The disc of radius sqrt(r_g^2 - 5 mm^2) = 8.66 mm holds about 235 points.
  EXPECT_GT(inside, 200u);
  EXPECT_EQ(report->parts[0].grasp_points, inside);
  EXPECT_EQ(report->parts[0].grasp_points_per_finger[0], inside);
  EXPECT_EQ(report->parts[0].contact_points, 0u);
  ASSERT_EQ(result.parts[0].fingers.size(), 1u);
  EXPECT_EQ(result.parts[0].fingers[0].finger, "thumb");
  EXPECT_EQ(result.parts[0].fingers[0].points_touched, inside);
  EXPECT_NEAR(result.parts[0].fingers[0].area_m2, inside * area / scene.p_PM.size(), 1e-12);
}

TEST(DemonstrationAnalyzerTest, CountsAccumulateOverFramesAndTrajectoriesAreKept) {
  const PlaneScene scene;
  DemonstrationAnalyzer analyzer = MakeAnalyzer({{"plate", scene.p_PM, 0.0}});
  const Eigen::Vector3d far = scene.X_CP * Eigen::Vector3d(0, 0, 0.2);
  ASSERT_TRUE(analyzer.AddFrame(0.0, {scene.X_CP}, std::vector{scene.p_CF()}).ok());
  ASSERT_TRUE(analyzer.AddFrame(0.1, {scene.X_CP}, std::vector{scene.p_CF()}).ok());
  ASSERT_TRUE(analyzer.AddFrame(0.2, {scene.X_CP}, std::vector{far}).ok());
  ASSERT_TRUE(analyzer.AddFrame(0.3, {scene.X_CP}, std::nullopt).ok());
  const DemonstrationResult result = analyzer.Result();
  EXPECT_EQ(result.frames, 4u);
  EXPECT_EQ(
      *std::max_element(result.parts[0].grasp_count.begin(), result.parts[0].grasp_count.end()),
      2.0f);
  ASSERT_EQ(result.parts[0].trajectory.size(), 4u);
  EXPECT_DOUBLE_EQ(result.parts[0].trajectory[3].t_s, 0.3);
  EXPECT_TRUE(result.parts[0].trajectory[3].X_CP.isApprox(scene.X_CP));
  ASSERT_EQ(result.fingertips.size(), 3u);  // the frame without glove data is not one
  EXPECT_TRUE(result.fingertips[2].p_CF[0].isApprox(far));
  EXPECT_EQ(result.parts[0].fingers[0].area_m2, 0.0);  // surface area unknown
}

TEST(DemonstrationAnalyzerTest, PartNotSeenUpdatesNothing) {
  const PlaneScene scene;
  const auto cube = testing::CubeSurfaceGrid(0.02f, 20);
  DemonstrationAnalyzer analyzer = MakeAnalyzer({{"plate", scene.p_PM, 0.01}, {"cube", cube, 0}});
  // The cube rests on the plate where the finger is, but the plate is not seen.
  Pose X_CB = scene.X_CP;
  X_CB.translation() += scene.X_CP.linear() * Eigen::Vector3d(0.005, -0.01, 0.0);
  auto report = analyzer.AddFrame(1.0, {std::nullopt, X_CB}, std::vector{scene.p_CF()});
  ASSERT_TRUE(report.ok());
  EXPECT_FALSE(report->parts[0].seen);
  EXPECT_TRUE(report->parts[1].seen);
  EXPECT_EQ(report->parts[0].grasp_points, 0u);
  EXPECT_EQ(report->parts[0].contact_points, 0u);
  EXPECT_EQ(report->parts[1].contact_points, 0u);  // no contact with an unseen part
  const DemonstrationResult result = analyzer.Result();
  for (float v : result.parts[0].grasp_count) ASSERT_EQ(v, 0.0f);
  for (float v : result.parts[0].contact_count) ASSERT_EQ(v, 0.0f);
  for (float v : result.parts[1].contact_count) ASSERT_EQ(v, 0.0f);
  EXPECT_TRUE(result.parts[0].trajectory.empty());
  EXPECT_EQ(result.parts[1].trajectory.size(), 1u);
  EXPECT_GT(report->parts[1].grasp_points, 0u);  // the finger touches the cube's bottom edge
}

TEST(DemonstrationAnalyzerTest, TouchingCubesMarkContactOnTheTouchingFacesOnly) {
  const float side = 0.02f;
  const auto cube = testing::CubeSurfaceGrid(side, 20);
  DemonstrationConfig config;
  config.contact_radius_m = 0.0005;
  auto created = DemonstrationAnalyzer::Create({{"a", cube, 0}, {"b", cube, 0}}, {}, config);
  ASSERT_TRUE(created.ok());
  DemonstrationAnalyzer analyzer = std::move(created).value();
  const Pose X_CA = SkewPose(1.1, {0.0, 0.1, 0.5});
  Pose X_AB = Pose::Identity();  // B on top of A, shifted 0.3 mm along y
  X_AB.translation() = Eigen::Vector3d(0, 0.0003, side);
  auto report = analyzer.AddFrame(0.0, {X_CA, X_CA * X_AB}, std::nullopt);
  ASSERT_TRUE(report.ok());
  const DemonstrationResult result = analyzer.Result();
  for (std::size_t i = 0; i < cube.size(); ++i) {
    const bool top = std::abs(cube[i].z() - side) < 1e-6f;
    const bool bottom = std::abs(cube[i].z()) < 1e-6f;
    EXPECT_EQ(result.parts[0].contact_count[i], top ? 1.0f : 0.0f) << cube[i].transpose();
    EXPECT_EQ(result.parts[1].contact_count[i], bottom ? 1.0f : 0.0f) << cube[i].transpose();
  }
  EXPECT_EQ(report->parts[0].contact_points, 21u * 21u);
  EXPECT_EQ(report->parts[1].contact_points, 21u * 21u);
  for (float v : result.parts[0].grasp_count) ASSERT_EQ(v, 0.0f);  // no glove data
}

TEST(DemonstrationAnalyzerTest, WeightingByDistanceGivesMoreToNearerPoints) {
  const PlaneScene scene;
  DemonstrationConfig config;
  config.weight_by_distance = true;
  DemonstrationAnalyzer analyzer = MakeAnalyzer({{"plate", scene.p_PM, 0}}, config);
  ASSERT_TRUE(analyzer.AddFrame(0.0, {scene.X_CP}, std::vector{scene.p_CF()}).ok());
  const DemonstrationResult result = analyzer.Result();
  const std::vector<double> d = scene.DistancesInCamera();
  std::vector<std::pair<double, float>> by_distance;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const float v = result.parts[0].grasp_count[i];
    if (d[i] > kGraspRadius) {
      EXPECT_EQ(v, 0.0f);
      continue;
    }
    EXPECT_NEAR(v, 1.0 - d[i] / kGraspRadius, 1e-4) << i;
    by_distance.emplace_back(d[i], v);
  }
  std::sort(by_distance.begin(), by_distance.end());
  ASSERT_GT(by_distance.size(), 10u);
  for (std::size_t k = 1; k < by_distance.size(); ++k) {
    EXPECT_GE(by_distance[k - 1].second + 1e-5f, by_distance[k].second);
  }
  EXPECT_GT(by_distance.front().second, 2.0f * by_distance.back().second);
}

TEST(DemonstrationAnalyzerTest, PointNearTwoFingertipsCountsOncePerFrame) {
  const PlaneScene scene;
  auto created = DemonstrationAnalyzer::Create({{"plate", scene.p_PM, 0}}, {"thumb", "index"}, {});
  ASSERT_TRUE(created.ok());
  DemonstrationAnalyzer analyzer = std::move(created).value();
  const Eigen::Vector3d index = scene.X_CP * (scene.p_PF + Eigen::Vector3d(0.004, 0, 0));
  auto report = analyzer.AddFrame(0.0, {scene.X_CP}, std::vector{scene.p_CF(), index});
  ASSERT_TRUE(report.ok());
  const auto& r = report->parts[0];
  EXPECT_LT(r.grasp_points, r.grasp_points_per_finger[0] + r.grasp_points_per_finger[1]);
  const DemonstrationResult result = analyzer.Result();
  EXPECT_EQ(
      *std::max_element(result.parts[0].grasp_count.begin(), result.parts[0].grasp_count.end()),
      1.0f);
  EXPECT_EQ(result.parts[0].fingers[1].finger, "index");
  EXPECT_EQ(result.parts[0].fingers[1].points_touched, r.grasp_points_per_finger[1]);
}

}  // namespace
}  // namespace graspd

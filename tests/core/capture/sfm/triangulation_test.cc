// Triangulation with known poses and track merging, on hand-built views.
#include "core/capture/sfm/triangulation.h"

#include <random>

#include <gtest/gtest.h>

#include "core/capture/sfm/track_builder.h"

namespace graspd {
namespace {

// Cameras on an arc 1 m from the origin, all looking at it (OpenCV axes).
std::vector<PinholeView> ArcViews(int count, double spread_deg) {
  Eigen::Matrix3d K;
  K << 600, 0, 320, 0, 600, 240, 0, 0, 1;
  std::vector<PinholeView> views;
  for (int i = 0; i < count; ++i) {
    const double a = (i - (count - 1) / 2.0) * spread_deg * M_PI / 180.0;
    const Eigen::Vector3d center(std::sin(a), 0.0, -std::cos(a));
    const Eigen::Vector3d z = (-center).normalized();
    const Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z).normalized();
    Pose X_WC = Pose::Identity();
    X_WC.linear() << x, z.cross(x), z;
    X_WC.translation() = center;
    views.push_back(PinholeView{K, X_WC.inverse()});
  }
  return views;
}

std::vector<Eigen::Vector3d> ScenePoints() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 50; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  return points;
}

std::vector<PixelObservation> Observe(const std::vector<PinholeView>& views,
                                      const Eigen::Vector3d& p_W) {
  std::vector<PixelObservation> obs;
  for (std::uint32_t v = 0; v < views.size(); ++v) obs.push_back({v, views[v].Project(p_W)});
  return obs;
}

// One pixel at 1 m with f = 600 px spans 1/600 m: the scene's pixel footprint.
constexpr double kPixelFootprintM = 1.0 / 600.0;

TEST(Triangulation, ExactProjectionsRecoverThePoints) {
  const std::vector<PinholeView> views = ArcViews(3, 10.0);
  for (const Eigen::Vector3d& p : ScenePoints()) {
    const TriangulatedPoint t = TriangulatePoint(views, Observe(views, p), {});
    ASSERT_EQ(t.status, TriangulationStatus::kOk);
    EXPECT_LT((t.p_W - p).norm(), 1e-6 * kPixelFootprintM);
    EXPECT_LT(t.max_reprojection_px, 1e-6);
    EXPECT_GT(t.max_angle_deg, 15.0);
  }
}

TEST(Triangulation, PixelNoiseStaysBelowATenthOfAPixel) {
  const std::vector<PinholeView> views = ArcViews(5, 10.0);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.1);
  double sum_error_m = 0.0, sum_reprojection_px = 0.0;
  const std::vector<Eigen::Vector3d> points = ScenePoints();
  for (const Eigen::Vector3d& p : points) {
    std::vector<PixelObservation> obs = Observe(views, p);
    for (PixelObservation& o : obs) o.uv_px += Eigen::Vector2d(noise(rng), noise(rng));
    const TriangulatedPoint t = TriangulatePoint(views, obs, {});
    ASSERT_EQ(t.status, TriangulationStatus::kOk);
    sum_error_m += (t.p_W - p).norm();
    // Reprojection of the estimate into noise-free pixels.
    for (std::uint32_t v = 0; v < views.size(); ++v) {
      sum_reprojection_px += (views[v].Project(t.p_W) - views[v].Project(p)).norm();
    }
  }
  const double n = static_cast<double>(points.size());
  EXPECT_LT(sum_reprojection_px / (n * static_cast<double>(views.size())), 0.1);
  // Depth is less certain than the image plane (baseline/depth ~ 0.7), so in
  // 3-D: a few tenths of a pixel's footprint at most.
  EXPECT_LT(sum_error_m / n, 0.5 * kPixelFootprintM);
}

TEST(Triangulation, PointBehindACameraIsRejected) {
  std::vector<PinholeView> views = ArcViews(2, 20.0);
  const Eigen::Vector3d p(0.02, 0.01, 0.0);
  std::vector<PixelObservation> obs = Observe(views, p);
  // A third camera on the far side, looking away from the point: its
  // observation is the mirror image of the point, consistent in projection.
  Pose X_WC = Pose::Identity();
  X_WC.translation() = Eigen::Vector3d(0, 0, -2.0);
  X_WC.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  views.push_back(PinholeView{views[0].K, X_WC.inverse()});
  const Eigen::Vector3d p_C = views[2].X_CW * p;
  ASSERT_LT(p_C.z(), 0.0);
  obs.push_back({2, (views[2].K * p_C).hnormalized()});
  EXPECT_EQ(TriangulatePoint(views, obs, {}).status, TriangulationStatus::kBehindCamera);
  // Without that camera the point is fine.
  obs.pop_back();
  EXPECT_EQ(TriangulatePoint(views, obs, {}).status, TriangulationStatus::kOk);
}

TEST(Triangulation, ABadMatchFailsTheReprojectionCheck) {
  const std::vector<PinholeView> views = ArcViews(3, 10.0);
  std::vector<PixelObservation> obs = Observe(views, Eigen::Vector3d(0.03, -0.02, 0.05));
  obs[1].uv_px.y() += 15.0;  // off the epipolar geometry of the other two
  EXPECT_EQ(TriangulatePoint(views, obs, {}).status, TriangulationStatus::kReprojection);
  // The robust variant drops the bad observation and keeps the other two.
  std::vector<bool> kept;
  const TriangulatedPoint t = TriangulateRobust(views, obs, {}, 2, &kept);
  EXPECT_EQ(t.status, TriangulationStatus::kOk);
  EXPECT_EQ(kept, (std::vector<bool>{true, false, true}));
  EXPECT_LT((t.p_W - Eigen::Vector3d(0.03, -0.02, 0.05)).norm(), 1e-6);
}

TEST(Triangulation, NearlyParallelRaysAreRejected) {
  const std::vector<PinholeView> views = ArcViews(2, 0.5);
  EXPECT_EQ(TriangulatePoint(views, Observe(views, Eigen::Vector3d(0, 0, 0)), {}).status,
            TriangulationStatus::kSmallAngle);
}

TEST(Triangulation, OneObservationIsDegenerate) {
  const std::vector<PinholeView> views = ArcViews(2, 10.0);
  std::vector<PixelObservation> obs = Observe(views, Eigen::Vector3d::Zero());
  obs.pop_back();
  EXPECT_EQ(TriangulatePoint(views, obs, {}).status, TriangulationStatus::kDegenerate);
}

TEST(TrackBuilder, MatchesAcrossThreeFramesBecomeOneTrack) {
  TrackBuilder builder({10, 10, 10, 10});
  builder.AddMatch({0, 3}, {1, 5});
  builder.AddMatch({1, 5}, {2, 7});
  builder.AddMatch({2, 7}, {3, 1});
  builder.AddMatch({0, 4}, {1, 6});  // a separate two-frame track
  std::size_t inconsistent = 0;
  const auto tracks = builder.Tracks(2, &inconsistent);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0], (std::vector<KeypointRef>{{0, 3}, {1, 5}, {2, 7}, {3, 1}}));
  EXPECT_EQ(tracks[1], (std::vector<KeypointRef>{{0, 4}, {1, 6}}));
  EXPECT_EQ(inconsistent, 0u);
  EXPECT_EQ(builder.Tracks(3).size(), 1u);
}

TEST(TrackBuilder, ATrackWithTwoKeypointsOfOneFrameIsDropped) {
  TrackBuilder builder({10, 10, 10});
  builder.AddMatch({0, 1}, {1, 1});
  builder.AddMatch({1, 1}, {2, 1});
  builder.AddMatch({2, 1}, {0, 2});  // chains frame 0's keypoints 1 and 2
  std::size_t inconsistent = 0;
  EXPECT_TRUE(builder.Tracks(2, &inconsistent).empty());
  EXPECT_EQ(inconsistent, 1u);
}

}  // namespace
}  // namespace graspd

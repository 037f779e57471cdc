#include <gtest/gtest.h>

#include <cmath>

#include "core/segmentation/convex_hull_2d.h"
#include "core/segmentation/oriented_box_fitter.h"
#include "core/segmentation/workspace_crop.h"

namespace graspd {
namespace {

// Corners and edges of a 0.2 x 0.1 x 0.05 box, yawed 30 degrees about z.
std::vector<Eigen::Vector3f> YawedBox(double yaw) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i <= 20; ++i) {
    for (int j = 0; j <= 10; ++j) {
      for (int k : {0, 5}) {
        const Eigen::Vector3d p(i * 0.01 - 0.1, j * 0.01 - 0.05, k * 0.01);
        pts.push_back((R * p + Eigen::Vector3d(1, 2, 0.7)).cast<float>());
      }
    }
  }
  return pts;
}

std::vector<std::uint32_t> All(std::size_t n) {
  std::vector<std::uint32_t> v(n);
  for (std::uint32_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

TEST(OrientedBoxFitterTest, SupportAlignedBoxRecoversYawAndSize) {
  const auto pts = YawedBox(0.5236);
  Plane table;
  table.normal = Eigen::Vector3d::UnitZ();
  table.d = -0.7;
  BoxFit fit = FitSupportAlignedBox(pts, All(pts.size()), table);
  EXPECT_NEAR(fit.box.size_m.x(), 0.2, 1e-5);
  EXPECT_NEAR(fit.box.size_m.y(), 0.1, 1e-5);
  EXPECT_NEAR(fit.box.size_m.z(), 0.05, 1e-5);
  EXPECT_NEAR(std::abs(fit.box.X_FB.linear().col(0).dot(
                  Eigen::Vector3d(std::cos(0.5236), std::sin(0.5236), 0))),
              1.0, 1e-6);
  EXPECT_EQ(fit.box.X_FB.linear().col(2), Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(fit.box.X_FB.linear().determinant(), 1.0, 1e-9);
  EXPECT_TRUE(fit.box.X_FB.translation().isApprox(Eigen::Vector3d(1, 2, 0.725), 1e-6));

  BoxFit extended = FitSupportAlignedBox(pts, All(pts.size()), table, 0.01, true);
  EXPECT_NEAR(extended.box.size_m.z(), 0.07, 1e-5);
}

TEST(OrientedBoxFitterTest, PcaBoxMajorAxisFirst) {
  const auto pts = YawedBox(1.0);
  BoxFit fit = FitPcaBox(pts, All(pts.size()));
  EXPECT_NEAR(fit.box.size_m.x(), 0.2, 1e-4);
  EXPECT_NEAR(fit.box.size_m.y(), 0.1, 1e-4);
  EXPECT_NEAR(fit.box.size_m.z(), 0.05, 1e-4);
}

TEST(ConvexHull2dTest, SquareWithInteriorAndCollinearPoints) {
  auto hull = ConvexHull2d({{0, 0}, {1, 0}, {0.5, 0}, {1, 1}, {0, 1}, {0.5, 0.5}});
  EXPECT_EQ(hull.size(), 4u);
  EXPECT_TRUE(InsideConvexPolygon(hull, {0.5, 0.5}));
  EXPECT_TRUE(InsideConvexPolygon(hull, {1.0, 0.5}));
  EXPECT_FALSE(InsideConvexPolygon(hull, {1.01, 0.5}));
  EXPECT_FALSE(InsideConvexPolygon(ConvexHull2d({{0, 0}, {1, 1}}), {0.5, 0.5}));
}

TEST(WorkspaceCropTest, KeepsFiniteInsideAndStrides) {
  PointCloud c;
  c.width = 4;
  c.height = 2;
  const float nan = std::nanf("");
  c.points = {{0, 0, 1}, {nan, 0, 1}, {0, 0, 5}, {0, 0, 1},
              {0, 0, 1}, {0, 0, 1},   {0, 0, 1}, {0, 0, 1}};
  AxisAlignedBox ws;
  ws.max_m.z() = 2;
  auto all = CropToWorkspace(c, ws);
  EXPECT_EQ(all.size(), 6u);
  EXPECT_EQ(all.source_index[1], 3u);
  auto strided = CropToWorkspace(c, std::nullopt, 2);  // pixels (0,0), (2,0)
  EXPECT_EQ(strided.size(), 2u);
  EXPECT_EQ(strided.source_index[1], 2u);
}

}  // namespace
}  // namespace graspd

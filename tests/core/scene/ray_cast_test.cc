#include "core/scene/ray_cast.h"

#include <cmath>

#include <gtest/gtest.h>

namespace graspd::scene {
namespace {

TEST(RayCastTest, DownwardRayHitsTableWhereExpected) {
  // From (0.1, 0.2, 1) along (1, 0, -1): z = 0 at t = 1, x = 1.1.
  const Ray ray{{0.1, 0.2, 1.0}, {1.0, 0.0, -1.0}};
  auto hit = IntersectTableTop(ray, {0.0, 0.0}, {2.0, 2.0}, 0.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 1.0, 1e-12);
  EXPECT_NEAR(ray.At(hit->t).x(), 1.1, 1e-12);
  EXPECT_EQ(hit->normal_W, Eigen::Vector3d::UnitZ());
}

TEST(RayCastTest, RayPastTheTableEdgeOrFromBelowMisses) {
  EXPECT_FALSE(IntersectTableTop({{0, 0, 1}, {3, 0, -1}}, {0, 0}, {2, 2}, 0.0));
  EXPECT_FALSE(IntersectTableTop({{0, 0, -1}, {0, 0, 1}}, {0, 0}, {2, 2}, 0.0));
  EXPECT_FALSE(IntersectTableTop({{0, 0, 1}, {1, 0, 0}}, {0, 0}, {2, 2}, 0.0));
}

TEST(RayCastTest, BoxTopAndSideFaces) {
  const Eigen::Vector3d size(0.2, 0.4, 0.5);
  auto top = IntersectStandingBox({{0.05, 0.1, 2.0}, {0, 0, -1}}, {0, 0}, 0.0, size);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->t, 1.5, 1e-12);
  EXPECT_TRUE(top->normal_W.isApprox(Eigen::Vector3d::UnitZ()));
  auto side = IntersectStandingBox({{-1.0, 0.0, 0.25}, {1, 0, 0}}, {0, 0}, 0.0, size);
  ASSERT_TRUE(side);
  EXPECT_NEAR(side->t, 0.9, 1e-12);
  EXPECT_TRUE(side->normal_W.isApprox(-Eigen::Vector3d::UnitX()));
  EXPECT_FALSE(IntersectStandingBox({{-1.0, 0.3, 0.25}, {1, 0, 0}}, {0, 0}, 0.0, size));
}

TEST(RayCastTest, YawedBoxFaceIsRotated) {
  // A 90° yaw swaps the footprint: the x-extent seen from -x is now 0.4 / 2.
  const double yaw = M_PI / 2;
  auto side = IntersectStandingBox({{-1.0, 0.0, 0.1}, {1, 0, 0}}, {0, 0}, yaw, {0.2, 0.4, 0.5});
  ASSERT_TRUE(side);
  EXPECT_NEAR(side->t, 0.8, 1e-12);
  EXPECT_NEAR(side->normal_W.x(), -1.0, 1e-12);
}

TEST(RayCastTest, CylinderSideAndCap) {
  auto side = IntersectUprightCylinder({{-1.0, 0.0, 0.05}, {1, 0, 0}}, {0.0, 0.0}, 0.03, 0.1);
  ASSERT_TRUE(side);
  EXPECT_NEAR(side->t, 0.97, 1e-12);
  EXPECT_TRUE(side->normal_W.isApprox(-Eigen::Vector3d::UnitX()));
  auto cap = IntersectUprightCylinder({{0.01, 0.01, 1.0}, {0, 0, -1}}, {0.0, 0.0}, 0.03, 0.1);
  ASSERT_TRUE(cap);
  EXPECT_NEAR(cap->t, 0.9, 1e-12);
  EXPECT_TRUE(cap->normal_W.isApprox(Eigen::Vector3d::UnitZ()));
  // Above the top: a horizontal ray passes over.
  EXPECT_FALSE(IntersectUprightCylinder({{-1.0, 0.0, 0.15}, {1, 0, 0}}, {0, 0}, 0.03, 0.1));
}

TEST(RayCastTest, ObliqueCylinderHitsLieOnTheSurface) {
  const Eigen::Vector2d c(0.2, -0.1);
  const double r = 0.04, h = 0.12;
  int hits = 0, side_hits = 0, cap_hits = 0;
  // Starting heights chosen so some rays reach the side wall and some the cap.
  for (int i = 0; i < 600; ++i) {
    const double a = -0.2 + 0.002 * (i % 200);
    const double z0 = 0.65 + 0.05 * (i / 200);
    const Ray ray{{0.2 + a, -1.0, z0}, {0.0, 1.1, -0.75}};
    auto hit = IntersectUprightCylinder(ray, c, r, h);
    if (!hit) continue;
    ++hits;
    const Eigen::Vector3d p = ray.At(hit->t);
    const double radial = std::hypot(p.x() - c.x(), p.y() - c.y());
    const bool on_side = std::abs(radial - r) < 1e-9 && p.z() >= -1e-9 && p.z() <= h + 1e-9;
    const bool on_cap = std::abs(p.z() - h) < 1e-9 && radial <= r + 1e-9;
    EXPECT_TRUE(on_side || on_cap) << "p = " << p.transpose();
    side_hits += on_side ? 1 : 0;
    cap_hits += on_cap ? 1 : 0;
    EXPECT_NEAR(hit->normal_W.norm(), 1.0, 1e-9);
    EXPECT_LE(hit->normal_W.dot(ray.direction_W), 1e-12);  // grazing rays give 0
  }
  EXPECT_GT(hits, 60);
  EXPECT_GT(side_hits, 10);
  EXPECT_GT(cap_hits, 10);
}

TEST(RayCastTest, SphereNearSideFirst) {
  auto hit = IntersectSphere({{0, 0, 1}, {0, 0, -2}}, {0, 0, 0.05}, 0.05);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 0.45, 1e-12);  // z = 0.1 at t = 0.45 with |d| = 2
  EXPECT_TRUE(hit->normal_W.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_FALSE(IntersectSphere({{0.2, 0, 1}, {0, 0, -1}}, {0, 0, 0.05}, 0.05));
}

}  // namespace
}  // namespace graspd::scene

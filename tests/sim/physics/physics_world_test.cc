// The physics world on its own: one friction coefficient per contact, fixed steps, rest, bounds.
#include "sim/physics/physics_world.h"

#include <gtest/gtest.h>

#include "tests/sim/support/box_object.h"

namespace graspd::sim {
namespace {

// A box sliding on the table decelerates at mu g: with v0 = 1 m/s it stops after v0^2 / (2 mu g).
double SlidingDistance(double mu) {
  PhysicsConfig config;
  config.friction = mu;
  PhysicsWorld world(config);
  const ObjectModel box = testing::BoxObject(0.06, 0.06, 0.03, 0.3);
  const int h = world.AddObject(box, Eigen::Isometry3d(Eigen::Translation3d(-0.3, 0, 0.0)));
  world.Settle(1.0);
  const double x0 = world.ObjectPose(h).translation().x();
  world.SetObjectVelocity(h, Eigen::Vector3d(1.0, 0, 0));
  world.Step(240);
  return world.ObjectPose(h).translation().x() - x0;
}

TEST(PhysicsWorldTest, OneFrictionCoefficientPerContactNotItsSquare) {
  // Bullet's default combiner multiplies the two bodies' values (0.5 x 0.5 = 0.25): 0.20 m.
  EXPECT_NEAR(SlidingDistance(0.5), 1.0 / (2 * 0.5 * 9.81), 0.01);
  EXPECT_NEAR(SlidingDistance(0.3), 1.0 / (2 * 0.3 * 9.81), 0.015);
}

TEST(PhysicsWorldTest, RestsOnTheTableTopAndReportsTightBounds) {
  PhysicsWorld world(PhysicsConfig{});
  const ObjectModel box = testing::BoxObject(0.04, 0.05, 0.1, 0.2);
  const int h = world.AddObject(box, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.02)));
  const double settle_s = world.Settle(3.0);
  EXPECT_GT(settle_s, 0.1);  // it fell 2 cm first
  EXPECT_LT(settle_s, 3.0);
  EXPECT_TRUE(world.AtRest());
  EXPECT_NEAR(world.time_s(), settle_s, 1e-9);
  Eigen::Vector3d lo, hi;
  world.ObjectBounds(h, &lo, &hi);
  EXPECT_NEAR(lo.z(), 0.0, 0.0015);  // on the table, within Bullet's contact softness
  EXPECT_NEAR(hi.z() - lo.z(), 0.1, 1e-4);
  EXPECT_NEAR(hi.x() - lo.x(), 0.04, 1e-4);  // upright: no measurable tilt
}

TEST(PhysicsWorldTest, AnObjectOffTheTableIsRemoved) {
  PhysicsWorld world(PhysicsConfig{});
  const ObjectModel box = testing::BoxObject(0.04, 0.04, 0.04, 0.1);
  world.AddObject(box,
                  Eigen::Isometry3d(Eigen::Translation3d(0.7, 0, 0.05)));  // beyond the 0.5 m edge
  const int kept = world.AddObject(box, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.001)));
  world.Settle(2.0);
  EXPECT_EQ(world.ObjectHandles(), std::vector<int>{kept});
}

TEST(PhysicsWorldTest, ValidateNamesTheField) {
  PhysicsConfig bad;
  bad.step_s = 0.1;
  ASSERT_TRUE(ValidatePhysicsConfig(bad).has_value());
  EXPECT_EQ(ValidatePhysicsConfig(bad)->field, "physics.step_s");
  bad = PhysicsConfig{};
  bad.friction = -1;
  EXPECT_EQ(ValidatePhysicsConfig(bad)->field, "physics.friction");
}

}  // namespace
}  // namespace graspd::sim

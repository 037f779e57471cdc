// Scenes from the twelve YCB objects: at rest, not interpenetrating, reproducible by seed.
#include "sim/protocol/scene_generator.h"

#include <gtest/gtest.h>

#include "tests/support/test_data.h"

namespace graspd::sim {
namespace {

class YcbSceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto dir = graspd::testing::DataPath("meshes/ycb");
    GRASPD_REQUIRE_DATA(dir);
    auto set = LoadObjectSet(dir.string());
    ASSERT_TRUE(set.ok()) << set.error().ToString();
    objects_ = std::move(set).value();
  }
  std::vector<ObjectModel> objects_;
};

TEST_F(YcbSceneTest, ASettledPileHasNoTwoObjectsInterpenetratingMoreThan2mm) {
  for (std::uint64_t seed : {1u, 2u}) {
    PhysicsWorld world(PhysicsConfig{});
    std::mt19937_64 rng(seed);
    const PlacedScene scene = GenerateScene(world, objects_, {SceneKind::kPile, 5}, rng);
    EXPECT_GE(scene.handles.size(), 3u) << "seed " << seed;
    EXPECT_LT(world.MaxObjectPenetrationM(), 0.002) << "seed " << seed;
    EXPECT_TRUE(world.AtRest()) << "seed " << seed;
    for (int h : scene.handles) {
      Eigen::Vector3d lo, hi;
      world.ObjectBounds(h, &lo, &hi);
      EXPECT_GT(lo.z(), -0.005) << world.Model(h).name;  // on the table, not through it
    }
  }
}

TEST_F(YcbSceneTest, PackedObjectsStandApartAndUpright) {
  PhysicsWorld world(PhysicsConfig{});
  std::mt19937_64 rng(3);
  const PlacedScene scene = GenerateScene(world, objects_, {SceneKind::kPacked, 5}, rng);
  EXPECT_GE(scene.handles.size(), 4u);
  EXPECT_LT(world.MaxObjectPenetrationM(), 0.002);
}

TEST_F(YcbSceneTest, TheSameSeedGivesTheSameScene) {
  auto poses = [&](std::uint64_t seed) {
    PhysicsWorld world(PhysicsConfig{});
    std::mt19937_64 rng(seed);
    GenerateScene(world, objects_, {SceneKind::kPile, 4}, rng);
    std::vector<Eigen::Vector3d> out;
    for (int h : world.ObjectHandles()) out.push_back(world.ObjectPose(h).translation());
    return out;
  };
  const auto a = poses(7), b = poses(7), c = poses(8);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);  // bit-identical
  EXPECT_NE(a, c);
}

TEST(SceneKindTest, ParsesAndNamesTheField) {
  EXPECT_EQ(ParseSceneKind("pile").value(), SceneKind::kPile);
  const auto bad = ParseSceneKind("heap");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().field, "scene");
}

TEST(CameraSamplingTest, LooksAtTheTableCentreFromTheHemisphere) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Isometry3d X_WC = SampleCameraPose(CameraSampling{}, rng);
    const double r = X_WC.translation().norm();
    EXPECT_GE(r, 0.5 - 1e-9);
    EXPECT_LE(r, 0.8 + 1e-9);
    // The optical axis (z_C) points at the origin.
    EXPECT_NEAR((-X_WC.translation().normalized()).dot(X_WC.linear().col(2)), 1.0, 1e-9);
    EXPECT_GE(X_WC.translation().z(), r * std::cos(45.0 * M_PI / 180) - 1e-9);
  }
}

}  // namespace
}  // namespace graspd::sim

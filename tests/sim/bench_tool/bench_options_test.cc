#include "sim/bench_tool/bench_options.h"

#include <gtest/gtest.h>

namespace graspd::sim {
namespace {

TEST(BenchOptionsTest, DefaultsPlanAUsableRun) {
  const auto plan = PlanBench(BenchOptions{});
  ASSERT_TRUE(plan.ok()) << plan.error().ToString();
  EXPECT_EQ(plan.value().round.scene.kind, SceneKind::kSingle);
  EXPECT_EQ(plan.value().round.scene.object_count, 1);
  EXPECT_DOUBLE_EQ(plan.value().round.physics.friction, 0.5);
  EXPECT_EQ(plan.value().service.input, BenchInput::kCloud);
  EXPECT_EQ(plan.value().service.planner, graspd::v1::PLANNER_AUTO);
  EXPECT_DOUBLE_EQ(plan.value().round.hand.gripper.max_force_n, 40.0);  // the RG2
}

TEST(BenchOptionsTest, GenerativeDefaultsToRgbdAndRefusesACloud) {
  BenchOptions o;
  o.planner = "generative";
  EXPECT_EQ(PlanBench(o).value().service.input, BenchInput::kRgbd);
  o.input = "cloud";
  const auto bad = PlanBench(o);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().field, "--input");
}

TEST(BenchOptionsTest, BadValuesNameTheirFlag) {
  const auto field_of = [](BenchOptions o) { return PlanBench(o).error().field; };
  BenchOptions o;
  o.scene = "heap";
  EXPECT_EQ(field_of(o), "--scene");
  o = {};
  o.planner = "magic";
  EXPECT_EQ(field_of(o), "--planner");
  o = {};
  o.rounds = 0;
  EXPECT_EQ(field_of(o), "--rounds");
  o = {};
  o.friction = -0.1;
  EXPECT_EQ(field_of(o), "--friction");
  o = {};
  o.gripper = "hand_of_god";
  EXPECT_EQ(field_of(o), "--gripper");
}

TEST(BenchOptionsTest, CameraRangesAreCheckedAndUsed) {
  BenchOptions o;
  o.camera_distance_m = {0.6, 0.7};
  o.camera_polar_deg = {10, 20};
  const auto plan = PlanBench(o);
  ASSERT_TRUE(plan.ok()) << plan.error().ToString();
  EXPECT_DOUBLE_EQ(plan.value().round.camera_sampling.min_distance_m, 0.6);
  EXPECT_DOUBLE_EQ(plan.value().round.camera_sampling.max_polar_deg, 20);
  o.camera_distance_m = {0.9, 0.7};
  EXPECT_EQ(PlanBench(o).error().field, "--camera-distance-m");
  o.camera_distance_m = {0.6, 0.7};
  o.camera_polar_deg = {0, 95};
  EXPECT_EQ(PlanBench(o).error().field, "--camera-polar-deg");
}

TEST(BenchOptionsTest, GrippersByName) {
  EXPECT_DOUBLE_EQ(GripperByName("robotiq_2f85").value().max_opening_m, 0.085);
  EXPECT_DOUBLE_EQ(GripperByName("onrobot_rg6").value().max_force_n, 120.0);
}

TEST(BenchOptionsTest, RoundSeedsDifferPerRoundAndRepeat) {
  EXPECT_EQ(RoundSeed(1, 0), RoundSeed(1, 0));
  EXPECT_NE(RoundSeed(1, 0), RoundSeed(1, 1));
  EXPECT_NE(RoundSeed(1, 0), RoundSeed(2, 0));
}

}  // namespace
}  // namespace graspd::sim

// Cornell scores of both depth planners on the 50 shared samples (crop protocol).
#include <gtest/gtest.h>

#include <iostream>

#include "core/generative/cornell_eval.h"
#include "core/generative/depth_grasp_planner.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

std::string RepoModelCard() {
  return graspd::testing::SourcePath("models/grconvnet3_cornell_rgbd_ch16/model_card.yaml");
}

void Print(const CornellEvalReport& r) {
  std::cout << r.planner << ": " << r.correct << "/" << r.samples << " = " << r.success_rate
            << ", mean " << r.mean_plan_ms << " ms per sample\n";
}

TEST(CornellScoreTest, GrConvNetThroughTheRunnerScoresAtLeast80Percent) {
  const auto model = testing::DataPath("models/grconvnet3_cornell_rgbd_ch16/model.onnx");
  GRASPD_REQUIRE_DATA(model);
  GRASPD_REQUIRE_DATA(testing::DataPath("cornell/pcd0100cpos.txt"));
  GenerativeModelSpec spec;
  spec.model_dir = model.parent_path().string();
  spec.card_path = RepoModelCard();
  spec.threads = 2;
  auto planner = LoadGenerativePlanner(spec);
  ASSERT_TRUE(planner.ok()) << planner.error().ToString();
  auto report = EvaluateOnCornell(**planner, testing::DataPath("cornell").string());
  ASSERT_TRUE(report.ok()) << report.error().ToString();
  Print(*report);
  EXPECT_EQ(report->samples, 50u);
  EXPECT_GE(report->success_rate, 0.80);
}

TEST(CornellScoreTest, AnalyticPlannerDoesNotRegress) {
  GRASPD_REQUIRE_DATA(testing::DataPath("cornell/pcd0100cpos.txt"));
  auto planner = MakeAnalyticDepthPlanner();
  auto report = EvaluateOnCornell(*planner, testing::DataPath("cornell").string());
  ASSERT_TRUE(report.ok()) << report.error().ToString();
  Print(*report);
  EXPECT_EQ(report->samples, 50u);
  // Measured 35/50 (70 %) with the crop protocol; a small margin for platform noise.
  EXPECT_GE(report->correct, 33u);
}

}  // namespace
}  // namespace graspd

// graspctl eval-cornell: parsing and an in-process run on a few real samples.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "client/graspctl/args.h"
#include "client/graspctl/commands.h"
#include "tests/support/test_data.h"

namespace graspd::graspctl {
namespace {

ParseOutcome Parse(std::vector<std::string> words) {
  std::vector<const char*> argv{"graspctl"};
  for (const std::string& w : words) argv.push_back(w.c_str());
  return ParseGraspctlArgs(static_cast<int>(argv.size()), argv.data());
}

TEST(EvalCornellArgsTest, ParsesEveryFlag) {
  ParseOutcome o = Parse({"eval-cornell", "/data/cornell", "--model", "/m", "--model-card",
                          "/m/card.yaml", "--protocol", "full", "--crop-size", "300", "--threads",
                          "1", "--max-samples", "5", "--json"});
  ASSERT_TRUE(o.args) << o.message;
  EXPECT_EQ(o.args->command, Command::kEvalCornell);
  const EvalCornellArgs& a = o.args->eval_cornell;
  EXPECT_EQ(a.dir, "/data/cornell");
  EXPECT_EQ(a.model_dir, "/m");
  EXPECT_EQ(a.model_card, "/m/card.yaml");
  EXPECT_EQ(a.protocol, "full");
  EXPECT_EQ(a.crop_size_px, 300);
  EXPECT_EQ(a.threads, 1);
  EXPECT_EQ(a.max_samples, 5);
  EXPECT_TRUE(a.json);
}

TEST(EvalCornellArgsTest, RejectsBadUsage) {
  EXPECT_EQ(Parse({"eval-cornell"}).exit_code, 2);
  EXPECT_EQ(Parse({"eval-cornell", "d", "--protocol", "half"}).exit_code, 2);
  EXPECT_EQ(Parse({"eval-cornell", "d", "--crop-size", "0"}).exit_code, 2);
  EXPECT_EQ(Parse({"eval-cornell", "d", "--model-card", "c.yaml"}).exit_code, 2);
}

TEST(EvalCornellCommandTest, AnalyticPlannerPrintsAJsonReport) {
  const auto dir = testing::DataPath("cornell");
  GRASPD_REQUIRE_DATA(dir / "pcd0100cpos.txt");
  ParseOutcome o = Parse({"eval-cornell", dir.string(), "--max-samples", "3", "--json"});
  ASSERT_TRUE(o.args) << o.message;
  std::ostringstream out, err;
  ASSERT_EQ(RunGraspctl(*o.args, out, err), kExitOk) << err.str();
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_EQ(j["samples"], 3);
  EXPECT_EQ(j["planner"], "analytic_depth");
  // Measured on the real data: the analytic planner's best grasp matches a
  // positive rectangle on each of pcd0100-pcd0102 (35/50 over the whole set,
  // bench/RESULTS.md); the summary agrees with the per-sample verdicts.
  EXPECT_EQ(j["correct"].get<int>(), 3);
  EXPECT_DOUBLE_EQ(j["success_rate"].get<double>(), 1.0);
  EXPECT_TRUE(j["mean_stage_ms"].contains("maps"));
  ASSERT_EQ(j["per_sample"].size(), 3u);
  int correct_samples = 0;
  for (const nlohmann::json& s : j["per_sample"]) {
    if (s["correct"].get<bool>()) ++correct_samples;
  }
  EXPECT_EQ(correct_samples, j["correct"].get<int>());
}

TEST(EvalCornellCommandTest, NetworkPlannerRunsThroughTheCommand) {
  const auto dir = testing::DataPath("cornell");
  const auto model = testing::DataPath("models/grconvnet3_cornell_rgbd_ch16");
  GRASPD_REQUIRE_DATA(model / "model.onnx");
  GRASPD_REQUIRE_DATA(dir / "pcd0100cpos.txt");
  const std::string card =
      graspd::testing::SourcePath("models/grconvnet3_cornell_rgbd_ch16/model_card.yaml");
  ParseOutcome o = Parse({"eval-cornell", dir.string(), "--model", model.string(), "--model-card",
                          card, "--max-samples", "2", "--json"});
  ASSERT_TRUE(o.args) << o.message;
  std::ostringstream out, err;
  ASSERT_EQ(RunGraspctl(*o.args, out, err), kExitOk) << err.str();
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_EQ(j["samples"], 2);
  EXPECT_EQ(j["planner"], "generative:grconvnet3_cornell_rgbd_ch16");
  EXPECT_TRUE(j["mean_stage_ms"].contains("forward"));
}

TEST(EvalCornellCommandTest, MissingFolderOrModelIsAnError) {
  std::ostringstream out, err;
  ParseOutcome o = Parse({"eval-cornell", "/nonexistent/cornell"});
  ASSERT_TRUE(o.args);
  EXPECT_EQ(RunGraspctl(*o.args, out, err), kExitUsage);
  EXPECT_NE(err.str().find("NOT_FOUND"), std::string::npos) << err.str();
  ParseOutcome m = Parse({"eval-cornell", "/nonexistent/cornell", "--model", "/nonexistent/m"});
  ASSERT_TRUE(m.args);
  std::ostringstream err2;
  EXPECT_EQ(RunGraspctl(*m.args, out, err2), kExitUsage);
  EXPECT_NE(err2.str().find("FAILED_PRECONDITION"), std::string::npos) << err2.str();
}

}  // namespace
}  // namespace graspd::graspctl

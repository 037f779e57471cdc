#include "sim/bench_tool/bench_report.h"

#include <gtest/gtest.h>

namespace graspd::sim {
namespace {

AttemptRecord Executed(int attempt, GraspOutcome outcome, double plan_ms) {
  AttemptRecord r;
  r.attempt = attempt;
  r.answer.has_grasp = true;
  r.answer.plan_ms = plan_ms;
  GraspExecution e;
  e.outcome = outcome;
  r.execution = e;
  return r;
}

TEST(BenchReportTest, QuantileInterpolates) {
  EXPECT_DOUBLE_EQ(Quantile({}, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(Quantile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4}, 1.0), 4.0);
}

TEST(BenchReportTest, SummaryCountsRatesAndReasons) {
  BenchIdentity id;
  id.scene = "pile";
  id.planner = "box";
  BenchSummary summary(id);
  RoundResult round;
  round.placed = {"a", "b", "c", "d"};
  round.attempts = 3;
  round.successes = 1;
  round.removed = 1;
  round.end_reason = "2 failures in a row";
  round.records = {Executed(0, GraspOutcome::kSuccess, 10),
                   Executed(1, GraspOutcome::kSlippedDuringLift, 20),
                   Executed(2, GraspOutcome::kSlippedDuringLift, 30)};
  summary.AddRound(round);
  RoundResult empty;
  empty.placed = {"e"};
  empty.end_reason = "no grasp";
  AttemptRecord none;
  none.answer.reason = "nothing";
  empty.records = {none};
  summary.AddRound(empty);
  const auto j = summary.ToJson(1.5);
  EXPECT_EQ(j["attempts"], 3);
  EXPECT_EQ(j["successes"], 1);
  EXPECT_DOUBLE_EQ(j["gsr"].get<double>(), 1.0 / 3);
  EXPECT_DOUBLE_EQ(j["dr"].get<double>(), 1.0 / 5);
  EXPECT_EQ(j["no_grasp"], 1);
  EXPECT_EQ(j["failures"]["slipped during lift"], 2);
  EXPECT_EQ(j["round_ends"]["no grasp"], 1);
  EXPECT_DOUBLE_EQ(j["friction"].get<double>(), 0.5);
  EXPECT_NE(summary.ToText(1.5).find("GSR 33.3 %"), std::string::npos);
}

TEST(BenchReportTest, AttemptLinesCarryOutcomeAndReason) {
  BenchIdentity id;
  id.scene = "single";
  id.planner = "antipodal";
  RoundResult round;
  round.seed = 42;
  const auto line = AttemptJson(id, round, 3, Executed(0, GraspOutcome::kCollisionOnApproach, 5));
  EXPECT_EQ(line["outcome"], "failure");
  EXPECT_EQ(line["reason"], "collision on approach");
  EXPECT_EQ(line["seed"], 42u);
  EXPECT_EQ(line["round"], 3);
  EXPECT_TRUE(line.contains("grasp_W"));
  EXPECT_TRUE(line.contains("camera_W"));  // the round's camera pose comes with every attempt
  AttemptRecord none;
  none.answer.reason = "no object";
  EXPECT_EQ(AttemptJson(id, round, 0, none)["outcome"], "no_grasp");
}

}  // namespace
}  // namespace graspd::sim

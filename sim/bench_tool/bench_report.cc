#include "sim/bench_tool/bench_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace graspd::sim {
namespace {

nlohmann::json PoseJson(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return {{"position_m", {X.translation().x(), X.translation().y(), X.translation().z()}},
          {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}};
}

double Round3(double v) { return std::round(v * 1000.0) / 1000.0; }

}  // namespace

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double at = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (values[hi] - values[lo]) * (at - static_cast<double>(lo));
}

nlohmann::json AttemptJson(const BenchIdentity& id, const RoundResult& round, int round_index,
                           const AttemptRecord& record) {
  nlohmann::json line = {{"scene", id.scene},
                         {"round", round_index},
                         {"seed", round.seed},
                         {"attempt", record.attempt},
                         {"planner", id.planner},
                         {"input", id.input},
                         {"camera_W", PoseJson(round.X_WC)},
                         {"objects_on_table", record.objects_on_table},
                         {"object", record.object}};
  if (!record.answer.has_grasp) {
    line["outcome"] = record.answer.error ? "planner_error" : "no_grasp";
    line["reason"] = record.answer.reason;
  } else {
    const GraspExecution& e = *record.execution;
    line["grasp_W"] = PoseJson(record.answer.X_WG);
    line["grasp_W"]["opening_m"] = record.answer.opening_m;
    line["grasp_W"]["score"] = record.answer.score;
    line["grasp_W"]["approach"] = record.answer.approach == ApproachKind::kTop ? "top" : "side";
    line["outcome"] = e.outcome == GraspOutcome::kSuccess ? "success" : "failure";
    line["reason"] = GraspOutcomeName(e.outcome);
    line["closed_opening_m"] = Round3(e.closed_opening_m);
  }
  line["plan_ms"] = record.answer.plan_ms;
  line["render_ms"] = record.render_ms;
  line["physics_s"] = record.physics_wall_s;
  return line;
}

void BenchSummary::AddRound(const RoundResult& round) {
  ++rounds_;
  attempts_ += round.attempts;
  successes_ += round.successes;
  placed_ += static_cast<int>(round.placed.size());
  removed_ += round.removed;
  ++round_ends_[round.end_reason];
  for (const AttemptRecord& r : round.records) {
    plan_ms_.push_back(r.answer.plan_ms);
    render_ms_.push_back(r.render_ms);
    if (!r.execution) {
      (r.answer.error ? errors_ : no_grasp_) += 1;
      continue;
    }
    physics_s_.push_back(r.physics_wall_s);
    if (r.execution->outcome != GraspOutcome::kSuccess)
      ++failures_[GraspOutcomeName(r.execution->outcome)];
  }
}

nlohmann::json BenchSummary::ToJson(double wall_s) const {
  nlohmann::json failures = nlohmann::json::object();
  for (const auto& [reason, n] : failures_) failures[reason] = n;
  nlohmann::json ends = nlohmann::json::object();
  for (const auto& [reason, n] : round_ends_) ends[reason] = n;
  return {{"summary", true},
          {"scene", id_.scene},
          {"planner", id_.planner},
          {"input", id_.input},
          {"object_set", id_.object_set},
          {"gripper", id_.gripper},
          {"seed", id_.seed},
          {"objects_per_scene", id_.objects_per_scene},
          {"friction", id_.urdf_friction ? nlohmann::json("urdf") : nlohmann::json(id_.friction)},
          {"sensor", id_.ideal_sensor ? "ideal" : "structured light"},
          {"rounds", rounds_},
          {"objects_placed", placed_},
          {"objects_removed", removed_},
          {"attempts", attempts_},
          {"successes", successes_},
          {"gsr", attempts_ > 0 ? static_cast<double>(successes_) / attempts_ : 0.0},
          {"dr", placed_ > 0 ? static_cast<double>(removed_) / placed_ : 0.0},
          {"no_grasp", no_grasp_},
          {"planner_errors", errors_},
          {"failures", failures},
          {"round_ends", ends},
          {"plan_ms_p50", Quantile(plan_ms_, 0.5)},
          {"plan_ms_p99", Quantile(plan_ms_, 0.99)},
          {"render_ms_p50", Quantile(render_ms_, 0.5)},
          {"physics_s_per_attempt_p50", Quantile(physics_s_, 0.5)},
          {"wall_s", wall_s}};
}

std::string BenchSummary::ToText(double wall_s) const {
  const nlohmann::json j = ToJson(wall_s);
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << "scene " << id_.scene << " x" << rounds_ << " rounds, planner " << id_.planner << " ("
    << id_.input << "), mu "
    << (id_.urdf_friction ? std::string("urdf") : nlohmann::json(id_.friction).dump()) << ", seed "
    << id_.seed << "\n  GSR " << 100.0 * j["gsr"].get<double>() << " % (" << successes_ << "/"
    << attempts_ << ")  DR " << 100.0 * j["dr"].get<double>() << " % (" << removed_ << "/"
    << placed_ << ")  no grasp " << no_grasp_ << "  errors " << errors_ << "\n  failures:";
  if (failures_.empty()) s << " none";
  for (const auto& [reason, n] : failures_) s << " " << reason << " " << n << ";";
  s << "\n  plan ms p50 " << j["plan_ms_p50"].get<double>() << " p99 "
    << j["plan_ms_p99"].get<double>() << ", render ms p50 " << j["render_ms_p50"].get<double>();
  s.precision(3);
  s << ", physics s/attempt p50 " << j["physics_s_per_attempt_p50"].get<double>();
  s.precision(1);
  s << ", wall " << wall_s << " s\n";
  return s.str();
}

}  // namespace graspd::sim

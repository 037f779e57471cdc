#pragma once
// graspd-sim-bench's report: one JSON object per attempt (and per round-ending "no grasp" or
// planner error) and a summary — grasp success rate (successes / attempts), declutter rate
// (objects removed / placed), failures by reason, plan ms p50 / p99, render ms, physics s per
// attempt, and the benchmark's fixed parameters (friction, sensor, protocol) so that every report
// says what it measured. Deterministic fields only in the lines' core (timings are separate
// members), so two runs with one seed can be compared with the timings dropped.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/protocol/clutter_removal.h"

namespace graspd::sim {

struct BenchIdentity {
  std::string scene, planner, input, object_set, gripper;
  std::uint64_t seed = 0;
  int objects_per_scene = 0;
  double friction = 0.5;
  bool urdf_friction = false;
  bool ideal_sensor = false;
};

nlohmann::json AttemptJson(const BenchIdentity& id, const RoundResult& round, int round_index,
                           const AttemptRecord& record);

class BenchSummary {
 public:
  explicit BenchSummary(BenchIdentity identity) : id_(std::move(identity)) {}
  void AddRound(const RoundResult& round);
  nlohmann::json ToJson(double wall_s) const;
  // A few lines for a terminal.
  std::string ToText(double wall_s) const;
  int attempts() const { return attempts_; }

 private:
  BenchIdentity id_;
  int rounds_ = 0, attempts_ = 0, successes_ = 0, placed_ = 0, removed_ = 0, no_grasp_ = 0,
      errors_ = 0;
  std::map<std::string, int> failures_, round_ends_;
  std::vector<double> plan_ms_, render_ms_, physics_s_;
};

// The q-quantile (0..1) by linear interpolation; 0 for an empty sample.
double Quantile(std::vector<double> values, double q);

}  // namespace graspd::sim

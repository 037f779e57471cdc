// Time from RobotService.Pick to the first motion command the simulated UR
// controller receives on its trajectory socket, and the whole pick, with
// graspd, graspd-bridge and the simulators on loopback (tests' cell fixture).
// Each pick places its object (the arm is empty-handed again). Cold = the first pick of a fresh
// cell (includes powering on, releasing the brakes, sending the control script and the program
// connecting back); warm = the second pick of a fresh cell, by the same arm. Manual time: one
// iteration = one pick; medians over repetitions:
//   build/bench/robot_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <thread>

#include "tests/robot_bridge/bridge/cell_fixture.h"

namespace graspd::bridge::testing {
namespace {

using Clock = std::chrono::steady_clock;

std::size_t MotionCommands(SimulatedCell& cell) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < cell.cell().arms.size(); ++i)
    n += cell.ur(i).motion_commands_received();
  return n;
}

// Where each pick puts its object down, so that the arm is free (empty-handed) for the next pick:
// without a place the first arm keeps holding and the next pick goes to the other, cold, arm.
Pose PlacePose() {
  Pose place = Pose::Identity();
  place.translation() = Eigen::Vector3d(0.0, 0.25, 0.08);
  place.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return place;
}

// Runs one pick and place; returns seconds from the call to the first new motion command, or a
// negative value when no motion command came within 30 s or the pick did not end PLACED.
// `stage_ms` gets the server's elapsed_ms at each stage of the progress stream.
double TimeToFirstMotion(SimulatedCell& cell, double* whole_s,
                         std::map<std::string, double>* stage_ms) {
  const std::size_t before = MotionCommands(cell);
  const auto start = Clock::now();
  std::vector<v1::PickResponse> progress;
  grpc::Status status;
  std::thread pick([&] { status = cell.Pick(&progress, 1.0, PlacePose()); });
  while (MotionCommands(cell) == before && Clock::now() - start < std::chrono::seconds(30)) {
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  const bool moved = MotionCommands(cell) != before;
  const double first = std::chrono::duration<double>(Clock::now() - start).count();
  pick.join();
  *whole_s = std::chrono::duration<double>(Clock::now() - start).count();
  for (const v1::PickResponse& p : progress) {
    (*stage_ms)[v1::PickStage_Name(p.stage())] = p.elapsed_ms();
  }
  const bool placed =
      status.ok() && !progress.empty() && progress.back().stage() == v1::PICK_STAGE_PLACED;
  return moved && placed ? first : -1.0;
}

// The benchmark's iterations, one pick each; an error (no motion) stops it.
void TimePicks(benchmark::State& state, SimulatedCell& cell) {
  double whole = 0;
  std::map<std::string, double> stage_ms;
  for (auto _ : state) {
    const double first_s = TimeToFirstMotion(cell, &whole, &stage_ms);
    if (first_s < 0) {
      state.SkipWithError("no motion within 30 s of the pick, or it did not end PLACED");
      break;
    }
    state.SetIterationTime(first_s);
  }
  state.counters["whole_pick_s"] = whole;
  for (const auto& [stage, ms] : stage_ms) state.counters[stage + "_ms"] = ms;
}

// One iteration per repetition, so that each repetition is one pick of its own cell and the
// reported aggregates (the command above) are medians over picks.
void BM_PickToFirstMotion_Cold(benchmark::State& state) {
  SimulatedCell cell;
  if (!cell.WaitAttached()) {
    state.SkipWithError("bridge did not attach");
    return;
  }
  TimePicks(state, cell);
}
BENCHMARK(BM_PickToFirstMotion_Cold)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);

// The second pick of a fresh cell: the first one powers the arm on, starts its program and
// places its object, so the second goes to the same, now warm, arm.
void BM_PickToFirstMotion_Warm(benchmark::State& state) {
  SimulatedCell cell;
  if (!cell.WaitAttached()) {
    state.SkipWithError("bridge did not attach");
    return;
  }
  double first_whole = 0;
  std::map<std::string, double> first_stages;
  if (TimeToFirstMotion(cell, &first_whole, &first_stages) < 0) {
    state.SkipWithError("the first pick did not move within 30 s or end PLACED");
    return;
  }
  TimePicks(state, cell);
}
BENCHMARK(BM_PickToFirstMotion_Warm)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace graspd::bridge::testing

BENCHMARK_MAIN();

// RTDE state stream over loopback: RtdeClient ← RtdeServer (simulated UR5) at
// 125 Hz and 500 Hz. Per rate: packages received vs expected for the window,
// lost (gaps in the controller timestamps, which advance exactly one period
// per package), late (client-side inter-arrival > 2 periods), inter-arrival
// p50 / p99 / max. One iteration per rate; --seconds=N sets the window
// (default 60), e.g.  rtde_bench --seconds=5
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "robot_bridge/sim/rtde/rtde_server.h"
#include "robot_bridge/ur/rtde/rtde_client.h"

namespace {

using Clock = std::chrono::steady_clock;
double g_seconds = 60;

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t i =
      static_cast<std::size_t>(std::lround(p * static_cast<double>(v.size() - 1)));
  return v[i];
}

void BM_RtdeStream(benchmark::State& state) {
  const double frequency_hz = static_cast<double>(state.range(0));
  const double period_s = 1.0 / frequency_hz;
  graspd::ur::SimulatedUrArm arm;
  arm.PowerOn(nullptr);
  arm.BrakeRelease(nullptr);
  auto server = graspd::ur::RtdeServer::Start(arm, "127.0.0.1", 0);
  if (!server.ok()) {
    state.SkipWithError(server.error().message.c_str());
    return;
  }
  graspd::ur::RtdeClientConfig config;
  config.port = (*server)->port();
  config.frequency_hz = frequency_hz;
  for (auto _ : state) {
    auto client = graspd::ur::RtdeClient::Connect(config);
    if (!client.ok()) {
      state.SkipWithError(client.error().message.c_str());
      return;
    }
    auto first = (*client)->Receive(std::chrono::milliseconds(1000));
    if (!first.ok()) {
      state.SkipWithError(first.error().message.c_str());
      return;
    }
    const auto start = Clock::now();
    auto last_arrival = start;
    double last_timestamp = first->timestamp_s;
    std::vector<double> inter_arrival_ms;
    inter_arrival_ms.reserve(static_cast<std::size_t>(g_seconds * frequency_hz) + 16);
    std::int64_t lost = 0, late = 0, received = 0;
    while (Clock::now() - start < std::chrono::duration<double>(g_seconds)) {
      auto sample = (*client)->Receive(std::chrono::milliseconds(1000));
      if (!sample.ok()) {
        state.SkipWithError(sample.error().message.c_str());
        return;
      }
      const auto now = Clock::now();
      const double gap_ms = std::chrono::duration<double, std::milli>(now - last_arrival).count();
      last_arrival = now;
      inter_arrival_ms.push_back(gap_ms);
      if (gap_ms > 2e3 * period_s) ++late;
      const auto steps = std::llround((sample->timestamp_s - last_timestamp) / period_s);
      if (steps > 1) lost += steps - 1;
      last_timestamp = sample->timestamp_s;
      ++received;
    }
    const double max_ms = inter_arrival_ms.empty()
                              ? 0
                              : *std::max_element(inter_arrival_ms.begin(), inter_arrival_ms.end());
    // Exact figures (the console table abbreviates counters to 3 digits).
    std::fprintf(stderr,
                 "rtde %.0f Hz, %.0f s: received %lld expected %.0f lost %lld late %lld "
                 "inter-arrival p50 %.3f p99 %.3f max %.3f ms\n",
                 frequency_hz, g_seconds, static_cast<long long>(received),
                 std::floor(g_seconds * frequency_hz), static_cast<long long>(lost),
                 static_cast<long long>(late), Percentile(inter_arrival_ms, 0.50),
                 Percentile(inter_arrival_ms, 0.99), max_ms);
    state.counters["received"] = static_cast<double>(received);
    state.counters["expected"] = std::floor(g_seconds * frequency_hz);
    state.counters["lost"] = static_cast<double>(lost);
    state.counters["late"] = static_cast<double>(late);
    state.counters["p50_ms"] = Percentile(inter_arrival_ms, 0.50);
    state.counters["p99_ms"] = Percentile(inter_arrival_ms, 0.99);
    state.counters["max_ms"] = max_ms;
  }
}
BENCHMARK(BM_RtdeStream)
    ->Arg(125)
    ->Arg(500)
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--seconds=", 10) == 0) {
      g_seconds = std::atof(argv[i] + 10);
    } else {
      args.push_back(argv[i]);
    }
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

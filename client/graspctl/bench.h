#pragma once
// Load generation: N clients, each with its own channel (and connection), call
// PlanGrasps with the same request back to back for a fixed time. Latency is
// measured per call on the client, transfer included.

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "client/graspd_client.h"

namespace graspd::graspctl {

struct BenchOptions {
  client::ClientOptions client;  // address, limits; each worker makes its own channel
  int clients = 1;
  std::chrono::milliseconds duration{5000};
  std::chrono::milliseconds deadline{30'000};
};

struct BenchReport {
  int clients = 0;
  double duration_s = 0;  // measured wall time
  std::uint64_t calls = 0;
  double throughput_per_s = 0;
  double p50_ms = 0, p90_ms = 0, p99_ms = 0, max_ms = 0;
  std::map<std::string, std::uint64_t> status_counts;  // "OK", "RESOURCE_EXHAUSTED", ...
};

BenchReport RunBench(const BenchOptions& options, const graspd::v1::PlanGraspsRequest& request);

// Nearest-rank percentile (q in [0, 100]) of unsorted samples; 0 when empty.
double Percentile(std::vector<double> samples, double q);

std::string BenchReportJson(const BenchReport& report);
std::string BenchReportText(const BenchReport& report);

}  // namespace graspd::graspctl

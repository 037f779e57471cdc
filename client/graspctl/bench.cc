#include "client/graspctl/bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

namespace graspd::graspctl {

double Percentile(std::vector<double> samples, double q) {
  if (samples.empty()) return 0.0;
  std::sort(samples.begin(), samples.end());
  const double rank = std::ceil(q / 100.0 * static_cast<double>(samples.size()));
  const std::size_t index =
      static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(samples.size()))) - 1;
  return samples[index];
}

BenchReport RunBench(const BenchOptions& options, const graspd::v1::PlanGraspsRequest& request) {
  using Clock = std::chrono::steady_clock;
  std::mutex mu;
  std::vector<double> latencies_ms;
  BenchReport report;
  report.clients = options.clients;
  const Clock::time_point start = Clock::now();
  const Clock::time_point end = start + options.duration;
  std::vector<std::thread> workers;
  for (int w = 0; w < options.clients; ++w) {
    workers.emplace_back([&, w] {
      client::ClientOptions own = options.client;
      own.exclusive_connection = true;
      client::GraspdClient client(own);
      std::vector<double> mine;
      std::map<std::string, std::uint64_t> counts;
      for (std::uint64_t i = 0; Clock::now() < end; ++i) {
        graspd::v1::PlanGraspsResponse response;
        client::CallOptions call;
        call.deadline = options.deadline;
        call.request_id = "bench-" + std::to_string(w) + "-" + std::to_string(i);
        const Clock::time_point t0 = Clock::now();
        const grpc::Status status = client.PlanGrasps(request, &response, call);
        mine.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        ++counts[client::StatusCodeName(status.error_code())];
      }
      std::lock_guard<std::mutex> lock(mu);
      latencies_ms.insert(latencies_ms.end(), mine.begin(), mine.end());
      for (const auto& [code, n] : counts) report.status_counts[code] += n;
    });
  }
  for (auto& t : workers) t.join();
  report.duration_s = std::chrono::duration<double>(Clock::now() - start).count();
  report.calls = latencies_ms.size();
  report.throughput_per_s = report.duration_s > 0 ? report.calls / report.duration_s : 0.0;
  report.p50_ms = Percentile(latencies_ms, 50);
  report.p90_ms = Percentile(latencies_ms, 90);
  report.p99_ms = Percentile(latencies_ms, 99);
  report.max_ms = Percentile(latencies_ms, 100);
  return report;
}

std::string BenchReportJson(const BenchReport& r) {
  nlohmann::json j;
  j["clients"] = r.clients;
  j["duration_s"] = r.duration_s;
  j["calls"] = r.calls;
  j["throughput_per_s"] = r.throughput_per_s;
  j["latency_ms"] = {{"p50", r.p50_ms}, {"p90", r.p90_ms}, {"p99", r.p99_ms}, {"max", r.max_ms}};
  j["status_counts"] = r.status_counts;
  return j.dump(2);
}

std::string BenchReportText(const BenchReport& r) {
  char line[256];
  std::snprintf(line, sizeof line,
                "%d client(s), %.1f s: %llu calls, %.1f calls/s; latency ms p50 %.2f  p90 %.2f  "
                "p99 %.2f  max %.2f\n",
                r.clients, r.duration_s, static_cast<unsigned long long>(r.calls),
                r.throughput_per_s, r.p50_ms, r.p90_ms, r.p99_ms, r.max_ms);
  std::ostringstream out;
  out << line;
  for (const auto& [code, n] : r.status_counts) out << "  " << code << ": " << n << "\n";
  return out.str();
}

}  // namespace graspd::graspctl

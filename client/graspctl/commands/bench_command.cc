#include "client/graspctl/commands/bench_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "client/graspctl/bench.h"
#include "client/graspctl/commands.h"
#include "client/graspctl/load_mix.h"
#include "client/graspctl/plan_request.h"
#include "core/io/cloud_file.h"

namespace graspd::graspctl {

AddedCommand AddBenchCommand(CLI::App& app, GraspctlArgs& args) {
  BenchArgs& bench = args.bench;
  auto text = std::make_shared<PlanOptionText>();
  CLI::App* cmd = app.add_subcommand("bench", "load test: N clients calling PlanGrasps");
  AddPlanOptions(*cmd, bench.plan, *text);
  cmd->add_option("--clients", bench.clients)->check(CLI::Range(1, 1024))->capture_default_str();
  cmd->add_option("--duration-s", bench.duration_s)
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--json", bench.json, "print the report as JSON");
  cmd->add_option("--mix", bench.mix, "call mix, e.g. plan=8,health=1,upload=1")
      ->capture_default_str();
  cmd->add_option("--server-pid", bench.server_pid,
                  "sample this local server's memory (VmRSS) before, during and after");
  cmd->add_option("--memory-before-s", bench.memory_before_s)
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--memory-after-s", bench.memory_after_s)
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  return {cmd, [&bench, text] {
            std::string problem = FinishPlanOptions(bench.plan, *text);
            std::string why;
            if (problem.empty() && !ParseLoadMix(bench.mix, &why)) {
              problem = UsageError("--mix: " + why);
            }
            return problem;
          }};
}

int RunBenchCommand(const GraspctlArgs& args, std::ostream& out, std::ostream& err) {
  Result<LoadedPlan> loaded = LoadPlan(args.bench.plan, false);
  if (!loaded.ok()) return ReportLocalError(loaded.error(), err);
  BenchOptions options;
  options.client = ClientOptionsFor(args);
  options.clients = args.bench.clients;
  options.duration = std::chrono::milliseconds(static_cast<long>(args.bench.duration_s * 1000));
  options.deadline = std::chrono::milliseconds(args.bench.plan.deadline_ms);
  std::string why;
  const std::optional<LoadMix> mix = ParseLoadMix(args.bench.mix, &why);
  if (!mix) return ReportLocalError(InvalidArgument("--mix", why), err);
  options.mix = *mix;
  if (mix->upload > 0) {
    // Uploads send a cloud file: the --cloud bytes as they are, else the
    // decoded cloud (--example, --packed) written as binary PCD.
    const v1::PlanGraspsRequest& r = loaded->request;
    if (r.has_cloud_file()) {
      options.upload_bytes = r.cloud_file().data();
      options.upload_format = r.cloud_file().format();
    } else if (loaded->cloud) {
      options.upload_bytes = WritePcd(*loaded->cloud, PcdEncoding::kBinary);
    } else {
      return ReportLocalError(
          InvalidArgument("--mix", "upload needs a cloud scene (--cloud or --example)"), err);
    }
  }
  options.server_pid = args.bench.server_pid;
  options.memory_before =
      std::chrono::milliseconds(static_cast<long>(args.bench.memory_before_s * 1000));
  options.memory_after =
      std::chrono::milliseconds(static_cast<long>(args.bench.memory_after_s * 1000));
  const BenchReport report = RunBench(options, loaded->request);
  out << (args.bench.json ? BenchReportJson(report) + "\n" : BenchReportText(report));
  if (options.server_pid > 0 && !report.memory) {
    err << "warning: no memory samples of process " << options.server_pid << "\n";
  }
  const auto ok = report.total.status_counts.find("OK");
  const bool all_ok = ok != report.total.status_counts.end() && ok->second == report.total.calls;
  return all_ok ? kExitOk : kExitRpcError;
}

}  // namespace graspd::graspctl

#include "client/graspctl/commands/eval_cornell_command.h"

#include <CLI/CLI.hpp>

#include <iomanip>
#include <memory>

#include <nlohmann/json.hpp>

#include "client/graspctl/commands.h"
#include "core/generative/cornell_eval.h"
#include "core/generative/depth_grasp_planner.h"

namespace graspd::graspctl {
namespace {

std::string CheckEvalCornellArgs(const EvalCornellArgs& args) {
  if (!args.model_card.empty() && args.model_dir.empty()) {
    return UsageError("--model-card: needs --model");
  }
  return "";
}

nlohmann::json ReportJson(const CornellEvalReport& r, const EvalCornellArgs& a) {
  nlohmann::json j;
  j["planner"] = r.planner;
  j["protocol"] = a.protocol;
  if (a.protocol == "crop") j["crop_size_px"] = a.crop_size_px;
  j["samples"] = r.samples;
  j["correct"] = r.correct;
  j["success_rate"] = r.success_rate;
  j["mean_plan_ms"] = r.mean_plan_ms;
  j["median_plan_ms"] = r.median_plan_ms;
  nlohmann::json stages = nlohmann::json::object();
  for (const StageTiming& t : r.mean_stage_ms) stages[t.stage] = t.ms;
  j["mean_stage_ms"] = stages;
  nlohmann::json per = nlohmann::json::array();
  for (const CornellSampleScore& s : r.per_sample) {
    nlohmann::json e{{"id", s.id}, {"correct", s.correct}, {"plan_ms", s.plan_ms}};
    if (s.planned) {
      e["grasp"] = {{"center_x_px", s.best.center_u_px},
                    {"center_y_px", s.best.center_v_px},
                    {"angle_rad", s.best.angle_rad},
                    {"width_px", s.best.width_px},
                    {"jaw_length_px", s.best.jaw_length_px}};
    }
    per.push_back(e);
  }
  j["per_sample"] = per;
  return j;
}

}  // namespace

AddedCommand AddEvalCornellCommand(CLI::App& app, GraspctlArgs& args) {
  EvalCornellArgs& eval = args.eval_cornell;
  CLI::App* cmd = app.add_subcommand(
      "eval-cornell", "score a depth planner on Cornell samples (rectangle metric, in process)");
  cmd->add_option("dir", eval.dir, "folder of pcdNNNNr.png, pcdNNNNd.tiff, pcdNNNNcpos.txt")
      ->required();
  cmd->add_option("--model", eval.model_dir,
                  "generative network folder (model.onnx); omitted = the analytic planner");
  cmd->add_option("--model-card", eval.model_card, "model card (default MODEL/model_card.yaml)");
  cmd->add_option("--threads", eval.threads, "OpenCV DNN threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--protocol", eval.protocol, "crop | full")
      ->check(CLI::IsMember({"crop", "full"}))
      ->capture_default_str();
  cmd->add_option("--crop-size", eval.crop_size_px, "crop side in pixels (crop protocol)")
      ->check(CLI::Range(8, 4096))
      ->capture_default_str();
  cmd->add_option("--max-samples", eval.max_samples, "0 = all")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_flag("--json", eval.json, "print the report as JSON");
  return {cmd, [&eval] { return CheckEvalCornellArgs(eval); }};
}

int RunEvalCornell(const GraspctlArgs& args, std::ostream& out, std::ostream& err) {
  const EvalCornellArgs& a = args.eval_cornell;
  std::unique_ptr<DepthGraspPlanner> planner;
  if (a.model_dir.empty()) {
    planner = MakeAnalyticDepthPlanner();
  } else {
    GenerativeModelSpec spec;
    spec.model_dir = a.model_dir;
    spec.card_path = a.model_card;
    spec.threads = a.threads;
    Result<std::unique_ptr<DepthGraspPlanner>> loaded = LoadGenerativePlanner(spec);
    if (!loaded.ok()) return ReportLocalError(loaded.error(), err);
    planner = std::move(*loaded);
  }
  CornellEvalOptions options;
  options.protocol = a.protocol == "full" ? CornellProtocol::kFull : CornellProtocol::kCrop;
  options.crop_size_px = a.crop_size_px;
  options.max_samples = static_cast<std::size_t>(a.max_samples);
  Result<CornellEvalReport> report = EvaluateOnCornell(*planner, a.dir, options);
  if (!report.ok()) return ReportLocalError(report.error(), err);
  if (a.json) {
    out << ReportJson(*report, a).dump() << "\n";
  } else {
    out << report->planner << " (" << a.protocol << "): " << report->correct << "/"
        << report->samples << " = " << std::fixed << std::setprecision(1)
        << 100.0 * report->success_rate << " %, mean " << report->mean_plan_ms
        << " ms per sample\n";
  }
  return kExitOk;
}

}  // namespace graspd::graspctl

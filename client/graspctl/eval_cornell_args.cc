#include "client/graspctl/eval_cornell_args.h"

#include <CLI/CLI.hpp>

namespace graspd::graspctl {

CLI::App* AddEvalCornellCommand(CLI::App& app, EvalCornellArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "eval-cornell", "score a depth planner on Cornell samples (rectangle metric, in process)");
  cmd->add_option("dir", args.dir, "folder of pcdNNNNr.png, pcdNNNNd.tiff, pcdNNNNcpos.txt")
      ->required();
  cmd->add_option("--model", args.model_dir,
                  "generative network folder (model.onnx); omitted = the analytic planner");
  cmd->add_option("--model-card", args.model_card, "model card (default MODEL/model_card.yaml)");
  cmd->add_option("--threads", args.threads, "OpenCV DNN threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--protocol", args.protocol, "crop | full")
      ->check(CLI::IsMember({"crop", "full"}))
      ->capture_default_str();
  cmd->add_option("--crop-size", args.crop_size_px, "crop side in pixels (crop protocol)")
      ->check(CLI::Range(8, 4096))
      ->capture_default_str();
  cmd->add_option("--max-samples", args.max_samples, "0 = all")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_flag("--json", args.json, "print the report as JSON");
  return cmd;
}

std::string CheckEvalCornellArgs(const EvalCornellArgs& args) {
  if (!args.model_card.empty() && args.model_dir.empty()) {
    return "error: INVALID_ARGUMENT: --model-card: needs --model";
  }
  return "";
}

}  // namespace graspd::graspctl

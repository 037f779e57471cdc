#pragma once
// `graspctl eval-cornell`: scores a depth-image planner on Cornell samples
// with the rectangle metric, in process (no server).
//
//   graspctl eval-cornell DIR [--model DIR] [--model-card FILE] [--threads N]
//       [--protocol crop|full] [--crop-size 224|300] [--max-samples N] [--json]
//
// --model: a generative network's folder (model.onnx); without it the analytic
// planner is scored. --model-card: the card (default DIR/model_card.yaml).
// --protocol crop: a --crop-size square around the mean of the ground-truth
// vertices (the usual protocol); full: the whole image.

#include <ostream>
#include <string>

#include "client/graspctl/command.h"

namespace graspd::graspctl {

struct EvalCornellArgs {
  std::string dir;
  std::string model_dir;
  std::string model_card;
  int threads = 2;
  std::string protocol = "crop";
  int crop_size_px = 224;
  int max_samples = 0;  // 0 = all
  bool json = false;
};

AddedCommand AddEvalCornellCommand(CLI::App& app, GraspctlArgs& args);
int RunEvalCornell(const GraspctlArgs& args, std::ostream& out, std::ostream& err);

}  // namespace graspd::graspctl

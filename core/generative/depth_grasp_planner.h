#pragma once
// Pipeline C (docs/architecture.md, Pipeline C): grasps from a depth image (optionally with
// registered colour), planned in image space as per-pixel quality / angle /
// width maps and lifted to 6-D top-down grasps in the camera frame C (approach
// along the optical axis +z; closing direction in the image plane). Two
// planners share this interface: the generative network runner (any GG-CNN /
// GR-ConvNet-family ONNX model described by its model card) and an analytic
// planner that needs no network. Thread-safe: Plan may be called from several
// threads (the network runner serialises its forward pass).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/common/stage_timing.h"
#include "core/common/stop_token.h"
#include "core/grasp/grasp.h"
#include "core/grasp/gripper.h"
#include "core/io/rgbd_image.h"

namespace graspd {

struct DepthPlanRequest {
  const DepthImage* depth = nullptr;  // metres; required
  const ColorImage* color = nullptr;  // registered to depth; networks that need it require it
  PinholeIntrinsics intrinsics;
  // Aim: only grasps centred inside this box (the output is masked; the input
  // is cropped to it only when crop_to_target is set).
  std::optional<ImageBox> target_box;
  bool crop_to_target = false;
  // Without a target: the square crop the planner sees, centred here (pixels,
  // x = column); std::nullopt = the image centre. The crop is shifted to lie
  // inside the image (the usual Cornell protocol).
  std::optional<Eigen::Vector2d> crop_center_px;
  // Side of that crop in original pixels; the network resizes it to its input
  // size. 0 = the network's input size; for the analytic planner 0 = the whole
  // image when crop_center_px is unset, else 224.
  int crop_size_px = 0;
  std::size_t max_grasps = 16;  // 0 = 16
  Gripper gripper;              // grasps wider than max_opening_m are dropped
};

// A request on `images`, which must outlive it: their depth, colour (when
// present) and intrinsics; every other member at its default.
inline DepthPlanRequest DepthPlanRequestFor(const RgbdImages& images) {
  DepthPlanRequest request;
  request.depth = &images.depth;
  request.color = images.color ? &*images.color : nullptr;
  request.intrinsics = images.intrinsics;
  return request;
}

struct DepthPlanResult {
  std::vector<Grasp> grasps_C;       // ranked, best first; image_grasp always set; frame C
  std::vector<StageTiming> timings;  // preprocess, forward (or maps), peaks (search + lift)
  std::string reason;                // why there are none, when there are none
};

class DepthGraspPlanner {
 public:
  virtual ~DepthGraspPlanner() = default;
  virtual const std::string& name() const = 0;  // "generative:<model>" or "analytic_depth"
  // INVALID_ARGUMENT naming "rgbd.depth" / "rgbd.color" / "target.image_box" for
  // a missing or wrongly sized image (depth vs intrinsics, colour vs depth),
  // all-zero depth, depth outside a plausible range (median of the valid pixels
  // above 20 m: millimetres declared as metres), a box outside the image;
  // "crop_size_px" when negative; "gripper.<member>" for an unusable gripper.
  // DEADLINE_EXCEEDED / CANCELLED from `stop` between stages.
  virtual Result<DepthPlanResult> Plan(const DepthPlanRequest& request,
                                       const StopToken& stop = {}) const = 0;
};

struct GenerativeModelSpec {
  std::string model_dir;  // holds model.onnx (or the file the card names)
  std::string card_path;  // empty = model_dir/model_card.yaml
  int threads = 1;        // OpenCV DNN threads for the forward pass
};

// INVALID_ARGUMENT naming "generative.threads" for threads < 1. The files are
// checked by LoadGenerativePlanner.
MaybeError ValidateGenerativeModelSpec(const GenerativeModelSpec& spec);

// FAILED_PRECONDITION naming "generative.model_dir" / "generative.card_path"
// for a missing or corrupt model or card, or a model whose inputs / outputs do
// not match its card (checked by a forward pass at load; the message names the
// card key, e.g. "outputs.quality"). INVALID_ARGUMENT naming
// "generative.threads" for threads < 1. The forward pass sets OpenCV's
// process-wide thread count (cv::setNumThreads) to spec.threads while it runs.
Result<std::unique_ptr<DepthGraspPlanner>> LoadGenerativePlanner(const GenerativeModelSpec& spec);

// The network-free planner.
std::unique_ptr<DepthGraspPlanner> MakeAnalyticDepthPlanner();

}  // namespace graspd

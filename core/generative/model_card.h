#pragma once
// The model card of a generative grasp network (GG-CNN / GR-ConvNet family):
// everything the runner needs to feed the network and read its maps, so a new
// model of the family needs a card, not code. YAML; see
// models/grconvnet3_cornell_rgbd_ch16/model_card.yaml for every key.
// Thread-safe (no shared state).

#include <string>
#include <vector>

#include "core/common/result.h"

namespace graspd {

enum class InputChannel { kDepth, kRed, kGreen, kBlue };

// How the network's angle maps relate to the image: the angle the network
// encodes as (cos 2θ, sin 2θ) turns from image x towards image y (y down), or
// the other way (y up, as the Cornell labels of GG-CNN / GR-ConvNet do).
enum class AngleConvention { kImageYDown, kImageYUp };

struct GenerativeModelCard {
  std::string name;
  std::string model_file = "model.onnx";  // relative to the model directory

  // input
  std::string input_name = "input";
  int input_width_px = 224, input_height_px = 224;
  std::vector<InputChannel> channels;  // order of the input planes
  // Fully convolutional: whole-image mode feeds the image at its own
  // resolution (rounded to size_multiple) instead of resizing it.
  bool any_input_size = false;
  int size_multiple = 1;

  // normalisation: depth − mean of the input, clipped to ±depth_clip_m;
  // colour value/colour_scale − mean over all colour planes of the input.
  double depth_clip_m = 1.0;
  double colour_scale = 255.0;

  // outputs (names of the network's output tensors, each 1x1xHxW)
  std::string quality_output = "pos";
  std::string cos_output = "cos";
  std::string sin_output = "sin";
  std::string width_output = "width";
  double width_scale_px = 150.0;  // width output × this = opening in input pixels
  AngleConvention angle_convention = AngleConvention::kImageYUp;

  // post-processing (input pixels)
  double quality_sigma_px = 2.0, angle_sigma_px = 2.0, width_sigma_px = 1.0;
  int peak_min_distance_px = 20;
  double peak_threshold = 0.2;
  double jaw_length_ratio = 0.5;  // jaw length px = opening px × this

  bool NeedsColour() const;
};

// FAILED_PRECONDITION naming "generative.card_path" for a missing or
// unreadable file, bad YAML, or a key with a missing / wrong-typed /
// out-of-range value (the message names the key, e.g. "input.width").
Result<GenerativeModelCard> LoadModelCard(const std::string& path);
Result<GenerativeModelCard> ParseModelCard(const std::string& yaml_text);

}  // namespace graspd

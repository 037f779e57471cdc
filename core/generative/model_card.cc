#include "core/generative/model_card.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

namespace graspd {
namespace {

const char kField[] = "generative.card_path";

Error CardError(const std::string& message) {
  return Error{ErrorCode::kFailedPrecondition, kField, message};
}

// Reads `section.key` into *out when present; an error when it has the wrong type.
template <typename T>
MaybeError Read(const YAML::Node& section, const std::string& section_name, const char* key, T* out,
                bool required = false) {
  const std::string where = section_name.empty() ? key : section_name + "." + key;
  // (A default-constructed YAML::Node is a defined null, so test the section first.)
  if (!section || !section[key]) {
    if (required) return CardError(where + ": missing");
    return std::nullopt;
  }
  try {
    *out = section[key].as<T>();
  } catch (const YAML::Exception&) {
    return CardError(where + ": wrong type");
  }
  return std::nullopt;
}

MaybeError ParseChannels(const YAML::Node& input, GenerativeModelCard* card) {
  const YAML::Node node = input ? input["channels"] : YAML::Node(YAML::NodeType::Undefined);
  if (!node || !node.IsSequence() || node.size() == 0) {
    return CardError("input.channels: a non-empty list of depth, red, green, blue is required");
  }
  card->channels.clear();
  for (const YAML::Node& item : node) {
    std::string name;
    try {
      name = item.as<std::string>();
    } catch (const YAML::Exception&) {
      return CardError("input.channels: items must be strings");
    }
    if (name == "depth") {
      card->channels.push_back(InputChannel::kDepth);
    } else if (name == "red") {
      card->channels.push_back(InputChannel::kRed);
    } else if (name == "green") {
      card->channels.push_back(InputChannel::kGreen);
    } else if (name == "blue") {
      card->channels.push_back(InputChannel::kBlue);
    } else {
      return CardError("input.channels: unknown channel '" + name + "'");
    }
  }
  return std::nullopt;
}

MaybeError CheckRanges(const GenerativeModelCard& c) {
  if (c.input_width_px < 8 || c.input_width_px > 4096)
    return CardError("input.width: out of range");
  if (c.input_height_px < 8 || c.input_height_px > 4096) {
    return CardError("input.height: out of range");
  }
  if (c.size_multiple < 1 || c.size_multiple > 256) {
    return CardError("input.size_multiple: out of range");
  }
  if (!(c.depth_clip_m > 0)) return CardError("normalisation.depth_clip_m: must be > 0");
  if (!(c.colour_scale > 0)) return CardError("normalisation.colour_scale: must be > 0");
  if (!(c.width_scale_px > 0)) return CardError("outputs.width_scale_px: must be > 0");
  for (double s : {c.quality_sigma_px, c.angle_sigma_px, c.width_sigma_px}) {
    if (!(s >= 0 && s <= 50)) return CardError("postprocess: sigmas must be in [0, 50]");
  }
  if (c.peak_min_distance_px < 1 || c.peak_min_distance_px > 1000) {
    return CardError("postprocess.peak_min_distance_px: out of range");
  }
  if (!(c.jaw_length_ratio > 0)) return CardError("postprocess.jaw_length_ratio: must be > 0");
  for (const std::string* name : {&c.input_name, &c.quality_output, &c.cos_output, &c.sin_output,
                                  &c.width_output, &c.model_file}) {
    if (name->empty()) return CardError("a name in the card is empty");
  }
  return std::nullopt;
}

}  // namespace

bool GenerativeModelCard::NeedsColour() const {
  for (InputChannel c : channels) {
    if (c != InputChannel::kDepth) return true;
  }
  return false;
}

Result<GenerativeModelCard> ParseModelCard(const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return CardError(std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) return CardError("the card must be a YAML mapping");
  GenerativeModelCard c;
  // Look-ups through a const node: the non-const operator[] inserts missing keys.
  const YAML::Node& card = root;
  const YAML::Node input = card["input"], norm = card["normalisation"], out = card["outputs"],
                   post = card["postprocess"];
  if (!input || !out) return CardError("input and outputs sections are required");
  std::string convention = "image_y_up";
  for (MaybeError e : {
           Read(card, "", "name", &c.name, true),
           Read(card, "", "model_file", &c.model_file),
           Read(input, "input", "name", &c.input_name, true),
           Read(input, "input", "width", &c.input_width_px, true),
           Read(input, "input", "height", &c.input_height_px, true),
           Read(input, "input", "any_size", &c.any_input_size),
           Read(input, "input", "size_multiple", &c.size_multiple),
           Read(norm, "normalisation", "depth_clip_m", &c.depth_clip_m),
           Read(norm, "normalisation", "colour_scale", &c.colour_scale),
           Read(out, "outputs", "quality", &c.quality_output, true),
           Read(out, "outputs", "cos2theta", &c.cos_output, true),
           Read(out, "outputs", "sin2theta", &c.sin_output, true),
           Read(out, "outputs", "width", &c.width_output, true),
           Read(out, "outputs", "width_scale_px", &c.width_scale_px, true),
           Read(out, "outputs", "angle_convention", &convention),
           Read(post, "postprocess", "quality_sigma_px", &c.quality_sigma_px),
           Read(post, "postprocess", "angle_sigma_px", &c.angle_sigma_px),
           Read(post, "postprocess", "width_sigma_px", &c.width_sigma_px),
           Read(post, "postprocess", "peak_min_distance_px", &c.peak_min_distance_px),
           Read(post, "postprocess", "peak_threshold", &c.peak_threshold),
           Read(post, "postprocess", "jaw_length_ratio", &c.jaw_length_ratio),
       }) {
    if (e) return *e;
  }
  if (convention == "image_y_up") {
    c.angle_convention = AngleConvention::kImageYUp;
  } else if (convention == "image_y_down") {
    c.angle_convention = AngleConvention::kImageYDown;
  } else {
    return CardError("outputs.angle_convention: expected image_y_up or image_y_down");
  }
  if (MaybeError e = ParseChannels(input, &c)) return *e;
  if (MaybeError e = CheckRanges(c)) return *e;
  return c;
}

Result<GenerativeModelCard> LoadModelCard(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return CardError("cannot read the model card '" + path + "'");
  std::ostringstream text;
  text << file.rdbuf();
  return ParseModelCard(text.str());
}

}  // namespace graspd

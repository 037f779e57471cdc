// ObjectDetector: loading and validating a YOLO network with OpenCV's DNN
// module, and running it on RGB images.
#include "core/detection/object_detector.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <utility>

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "core/detection/model_files.h"
#include "core/detection/yolo_output_decoder.h"

namespace graspd {
namespace {

using detection_internal::BoxUnits;
using detection_internal::Candidate;
using detection_internal::DecodeOptions;
using detection_internal::InputMapping;
using detection_internal::YoloRows;

constexpr int kDefaultInputPx = 320;
// Far above any camera; keeps a hostile size from turning into a huge allocation.
constexpr std::uint64_t kMaxImagePixels = std::uint64_t{1} << 26;
// Darknet's letterbox grey (0.5 of full scale).
const cv::Scalar kLetterboxGrey(127, 127, 127);

Error Precondition(std::string field, std::string message) {
  return Error{ErrorCode::kFailedPrecondition, std::move(field), std::move(message)};
}

bool IsOnnx(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".onnx";
}

MaybeError CheckReadableFile(const std::string& path, const std::string& field, const char* what) {
  std::error_code ec;
  if (path.empty()) return Precondition(field, std::string("no ") + what + " path given");
  if (!std::filesystem::is_regular_file(path, ec)) {
    return Precondition(field,
                        std::string(what) + " '" + path + "' does not exist or is not a file");
  }
  return std::nullopt;
}

MaybeError ValidateNumbers(const DetectorConfig& c) {
  const auto unit = [](float v) { return v >= 0.0f && v <= 1.0f; };  // false for NaN
  if (!unit(c.confidence_threshold)) {
    return InvalidArgument("detector.confidence_threshold",
                           std::to_string(c.confidence_threshold) + " is outside [0, 1]");
  }
  if (!unit(c.nms_iou_threshold)) {
    return InvalidArgument("detector.nms_iou_threshold",
                           std::to_string(c.nms_iou_threshold) + " is outside [0, 1]");
  }
  if (c.input_width_px < 0) {
    return InvalidArgument("detector.input_width_px", std::to_string(c.input_width_px) + " < 0");
  }
  if (c.input_height_px < 0) {
    return InvalidArgument("detector.input_height_px", std::to_string(c.input_height_px) + " < 0");
  }
  if (c.threads < 0) return InvalidArgument("detector.threads", std::to_string(c.threads) + " < 0");
  return std::nullopt;
}

std::string ShapeOf(const cv::Mat& m) {
  if (m.dims == 0) return "empty";
  std::string s = std::to_string(m.size[0]);
  for (int i = 1; i < m.dims; ++i) {
    s.push_back('x');
    s.append(std::to_string(m.size[i]));
  }
  return s;
}

// The rows of one output: 2-D N x C, or 3-D 1 x N x C (common ONNX exports).
bool AsYoloRows(const cv::Mat& out, YoloRows& rows) {
  if (out.type() != CV_32F || !out.isContinuous()) return false;
  if (out.dims == 2) {
    rows = YoloRows{out.ptr<float>(), out.size[0], out.size[1]};
  } else if (out.dims == 3 && out.size[0] == 1) {
    rows = YoloRows{out.ptr<float>(), out.size[1], out.size[2]};
  } else {
    return false;
  }
  return rows.cols >= 6;
}

// Weight floats held by the loaded layers; region (YOLO) layers keep their
// anchors as a blob, which the .weights file does not hold.
std::uint64_t LayerWeightBytes(const cv::dnn::Net& net) {
  std::uint64_t floats = 0;
  for (const std::string& name : net.getLayerNames()) {
    const cv::Ptr<cv::dnn::Layer> layer = net.getLayer(net.getLayerId(name));
    if (layer->type == "Region") continue;
    for (const cv::Mat& blob : layer->blobs) floats += blob.total();
  }
  return floats * sizeof(float);
}

// Runs the network on a blob; cv::Exception is the caller's to catch.
std::vector<cv::Mat> Forward(cv::dnn::Net& net, const std::vector<std::string>& output_names,
                             const cv::Mat& blob) {
  net.setInput(blob);
  std::vector<cv::Mat> outs;
  net.forward(outs, output_names);
  return outs;
}

// OpenCV 4.6 reads a truncated (or another .cfg's) darknet weights file
// without complaint; the layers' weight count must match the file's payload.
MaybeError CheckDarknetWeightsSize(const cv::dnn::Net& net, const DetectorConfig& config) {
  auto payload =
      detection_internal::ReadDarknetPayloadBytes(config.model_path, "detector.model_path");
  if (!payload.ok()) return payload.error();
  std::uint64_t needed = 0;
  try {
    needed = LayerWeightBytes(net);
  } catch (const cv::Exception& e) {
    return Precondition("detector.model_path", std::string("cannot inspect layers: ") + e.err);
  }
  if (*payload == needed) return std::nullopt;
  return Precondition("detector.model_path",
                      "'" + config.model_path + "' holds " + std::to_string(*payload) +
                          " bytes of weights but the layers of '" + config.config_path + "' need " +
                          std::to_string(needed) + " (truncated, or weights of another .cfg)");
}

// Every output must be YOLO rows with one class column per name.
MaybeError CheckYoloOutputs(const std::vector<cv::Mat>& outs,
                            const std::vector<std::string>& output_names, std::size_t names,
                            const DetectorConfig& config) {
  if (outs.empty()) return Precondition("detector.model_path", "the network has no outputs");
  for (std::size_t i = 0; i < outs.size(); ++i) {
    YoloRows rows;
    const std::string name = i < output_names.size() ? output_names[i] : "?";
    if (!AsYoloRows(outs[i], rows)) {
      return Precondition("detector.model_path",
                          "output '" + name + "' has shape " + ShapeOf(outs[i]) +
                              "; a YOLO detector outputs float rows N x (5 + classes)");
    }
    const auto classes = static_cast<std::size_t>(rows.cols - 5);
    if (classes != names) {
      return Precondition("detector.names_path", std::to_string(names) + " class names in '" +
                                                     config.names_path + "' but output '" + name +
                                                     "' has " + std::to_string(classes) +
                                                     " classes");
    }
  }
  return std::nullopt;
}

}  // namespace

MaybeError ValidateDetectorConfig(const DetectorConfig& config) { return ValidateNumbers(config); }

struct ObjectDetector::Impl {
  DetectorConfig config;  // with the input size resolved
  std::vector<std::string> names;
  std::vector<std::string> output_names;
  DecodeOptions decode;
  mutable std::mutex mutex;  // cv::dnn::Net::forward is not reentrant
  mutable cv::dnn::Net net;
};

ObjectDetector::ObjectDetector(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ObjectDetector::~ObjectDetector() = default;

Result<std::unique_ptr<ObjectDetector>> ObjectDetector::Load(const DetectorConfig& config) {
  if (auto e = ValidateNumbers(config)) return *e;
  if (auto e = CheckReadableFile(config.model_path, "detector.model_path", "model")) return *e;
  const bool onnx = IsOnnx(config.model_path);
  if (!onnx) {
    if (config.config_path.empty()) {
      return Precondition("detector.config_path",
                          "a darknet model needs its .cfg (or give an .onnx model)");
    }
    if (auto e = CheckReadableFile(config.config_path, "detector.config_path", "darknet config")) {
      return *e;
    }
  }
  if (auto e = CheckReadableFile(config.names_path, "detector.names_path", "class names file")) {
    return *e;
  }
  auto names = detection_internal::ReadClassNames(config.names_path, "detector.names_path");
  if (!names.ok()) return names.error();

  auto impl = std::make_unique<Impl>();
  impl->config = config;
  impl->names = std::move(names).value();
  if (!onnx && (config.input_width_px == 0 || config.input_height_px == 0)) {
    auto size =
        detection_internal::ReadDarknetInputSize(config.config_path, "detector.config_path");
    if (!size.ok()) return size.error();
    if (impl->config.input_width_px == 0) impl->config.input_width_px = size->width_px;
    if (impl->config.input_height_px == 0) impl->config.input_height_px = size->height_px;
  }
  if (impl->config.input_width_px == 0) impl->config.input_width_px = kDefaultInputPx;
  if (impl->config.input_height_px == 0) impl->config.input_height_px = kDefaultInputPx;
  // OpenCV's darknet region layer multiplies objectness in and reports
  // normalized boxes; ONNX exports are decoded from the raw columns.
  impl->decode.class_scores_include_objectness = !onnx;
  impl->decode.units = onnx ? BoxUnits::kAuto : BoxUnits::kNormalized;
  impl->decode.confidence_threshold = config.confidence_threshold;

  try {
    impl->net = onnx ? cv::dnn::readNetFromONNX(config.model_path)
                     : cv::dnn::readNetFromDarknet(config.config_path, config.model_path);
  } catch (const cv::Exception& e) {
    return Precondition("detector.model_path",
                        "OpenCV cannot load '" + config.model_path +
                            "' (corrupt, or not a model of this kind): " + e.err);
  }
  if (impl->net.empty()) {
    return Precondition("detector.model_path",
                        "OpenCV loaded an empty network from '" + config.model_path + "'");
  }
  if (!onnx) {
    if (auto e = CheckDarknetWeightsSize(impl->net, config)) return *e;
  }
  if (config.threads > 0) cv::setNumThreads(config.threads);  // process-wide (documented)

  // One probe pass: proves the network takes a 3-channel image of the chosen
  // size and that its outputs are YOLO rows with as many classes as names.
  std::vector<cv::Mat> outs;
  try {
    impl->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    impl->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    impl->output_names = impl->net.getUnconnectedOutLayersNames();
    const cv::Mat grey(impl->config.input_height_px, impl->config.input_width_px, CV_8UC3,
                       kLetterboxGrey);
    outs = Forward(impl->net, impl->output_names, cv::dnn::blobFromImage(grey, 1.0 / 255.0));
  } catch (const cv::Exception& e) {
    return Precondition("detector.model_path",
                        "'" + config.model_path + "' does not run on a 1x3x" +
                            std::to_string(impl->config.input_height_px) + "x" +
                            std::to_string(impl->config.input_width_px) +
                            " RGB image, so it is not a YOLO detector: " + e.err);
  }
  if (auto e = CheckYoloOutputs(outs, impl->output_names, impl->names.size(), config)) return *e;
  return std::unique_ptr<ObjectDetector>(new ObjectDetector(std::move(impl)));
}

Result<std::vector<Detection>> ObjectDetector::Detect(const ColorImage& image,
                                                      const std::string& field) const {
  if (image.width_px == 0 || image.height_px == 0) {
    return InvalidArgument(field, "empty image (" + std::to_string(image.width_px) + "x" +
                                      std::to_string(image.height_px) + ")");
  }
  const std::uint64_t pixels = std::uint64_t{image.width_px} * image.height_px;
  if (pixels > kMaxImagePixels) {
    return InvalidArgument(field, "image of " + std::to_string(pixels) + " pixels exceeds " +
                                      std::to_string(kMaxImagePixels));
  }
  if (image.rgb.size() != pixels * 3) {
    return InvalidArgument(field,
                           "rgb holds " + std::to_string(image.rgb.size()) +
                               " bytes, expected width*height*3 = " + std::to_string(pixels * 3));
  }
  const Impl& d = *impl_;
  const int w = static_cast<int>(image.width_px);
  const int h = static_cast<int>(image.height_px);
  const int nw = d.config.input_width_px;
  const int nh = d.config.input_height_px;
  const InputMapping mapping = d.config.letterbox
                                   ? detection_internal::LetterboxMapping(w, h, nw, nh)
                                   : detection_internal::ResizeMapping(w, h, nw, nh);
  std::vector<Candidate> candidates;
  try {
    // Read-only view of the caller's pixels; the network takes RGB, as stored.
    const cv::Mat rgb(h, w, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
    cv::Mat blob;
    if (d.config.letterbox) {
      cv::Mat canvas(nh, nw, CV_8UC3, kLetterboxGrey);
      cv::resize(rgb,
                 canvas(cv::Rect(mapping.pad_x_px, mapping.pad_y_px, mapping.resized_width_px,
                                 mapping.resized_height_px)),
                 cv::Size(mapping.resized_width_px, mapping.resized_height_px), 0, 0,
                 cv::INTER_LINEAR);
      blob = cv::dnn::blobFromImage(canvas, 1.0 / 255.0);
    } else {
      blob = cv::dnn::blobFromImage(rgb, 1.0 / 255.0, cv::Size(nw, nh));
    }
    std::vector<cv::Mat> outs;
    {
      const std::lock_guard<std::mutex> lock(d.mutex);
      outs = Forward(d.net, d.output_names, blob);
    }
    for (const cv::Mat& out : outs) {
      YoloRows rows;
      if (AsYoloRows(out, rows))
        detection_internal::DecodeYoloRows(rows, d.decode, mapping, candidates);
    }
  } catch (const cv::Exception& e) {
    return Error{ErrorCode::kInternal, field,
                 std::string("detector forward pass failed: ") + e.err};
  }
  std::vector<Detection> detections;
  for (const Candidate& c :
       detection_internal::SuppressPerClass(candidates, d.config.nms_iou_threshold)) {
    if (c.class_id < 0 || static_cast<std::size_t>(c.class_id) >= d.names.size()) continue;
    detections.push_back(
        Detection{c.class_id, d.names[static_cast<std::size_t>(c.class_id)], c.confidence, c.box});
  }
  return detections;
}

const std::vector<std::string>& ObjectDetector::class_names() const { return impl_->names; }

std::optional<int> ObjectDetector::ClassId(std::string_view name) const {
  const auto& names = impl_->names;
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  return static_cast<int>(it - names.begin());
}

const DetectorConfig& ObjectDetector::config() const { return impl_->config; }

}  // namespace graspd

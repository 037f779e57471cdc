#pragma once
// A CNN object detector (YOLO family) on OpenCV's DNN module: darknet
// (.cfg + .weights) or ONNX models, class names from a text file (one per
// line), resize or letterbox to the network input, per-class NMS. Boxes come
// back in the input image's pixels, clipped to it. OpenCV stays in the .cc.
// Output rows are (cx, cy, w, h, objectness, class scores...); confidence =
// objectness x best class score. OpenCV's darknet region layer already
// multiplies the two and zeroes products below 0.2, so darknet models never
// report a confidence below 0.2 whatever the threshold. Darknet boxes are
// fractions of the network input; ONNX boxes are taken as fractions when every
// centre lies in [0, 1], else as network-input pixels.
// Runs on OpenCV's own CPU backend (DNN_BACKEND_OPENCV, DNN_TARGET_CPU).
// Thread-safe: Detect serialises on the one network (cv::dnn::Net::forward is
// not reentrant); run one detector per thread for parallel detection.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/io/rgbd_image.h"

namespace graspd {

struct DetectorConfig {
  std::string model_path;   // darknet .weights or an .onnx file
  std::string config_path;  // darknet .cfg; empty for ONNX
  std::string names_path;   // class names, one per line
  int input_width_px = 0;   // 0 = the .cfg's [net] width/height (darknet) or 320 (ONNX)
  int input_height_px = 0;
  bool letterbox = false;              // keep the aspect ratio, pad with grey
  float confidence_threshold = 0.25f;  // objectness x class score
  float nms_iou_threshold = 0.45f;
  // > 0: Load calls cv::setNumThreads(threads), which is PROCESS-WIDE (every
  // OpenCV call in the process, every detector); 0 leaves OpenCV's setting.
  int threads = 0;
};

// INVALID_ARGUMENT naming "detector.<member>" for a threshold outside [0, 1]
// or a negative size / threads. The files are checked by ObjectDetector::Load.
MaybeError ValidateDetectorConfig(const DetectorConfig& config);

struct Detection {
  int class_id = 0;
  std::string label;
  float confidence = 0.0f;
  ImageBox box;  // pixels of the input image, non-empty, inside it
};

class ObjectDetector {
 public:
  // A model whose path ends in ".onnx" (any case) is ONNX, anything else darknet.
  // Load runs one probe pass on a grey image to check the network.
  // FAILED_PRECONDITION naming "detector.model_path" / "detector.config_path" /
  // "detector.names_path" for a missing or unreadable file, a network OpenCV
  // cannot load, a network that does not run on a 3-channel image or whose
  // outputs are not YOLO rows (model_path), or a names file whose count does
  // not match the network's classes (names_path); INVALID_ARGUMENT naming
  // "detector.<field>" for thresholds outside [0, 1] or a negative size/threads.
  static Result<std::unique_ptr<ObjectDetector>> Load(const DetectorConfig& config);
  ~ObjectDetector();

  // Detections sorted by decreasing confidence. INVALID_ARGUMENT naming
  // `field` for an empty image, one whose buffer does not match its size, or
  // one above 2^26 pixels; INTERNAL if OpenCV fails during the pass.
  Result<std::vector<Detection>> Detect(const ColorImage& image,
                                        const std::string& field = "color") const;

  const std::vector<std::string>& class_names() const;
  // The class id of `name` (exact, case-sensitive), or std::nullopt.
  std::optional<int> ClassId(std::string_view name) const;
  // The config as loaded, with input_width_px / input_height_px resolved.
  const DetectorConfig& config() const;

 private:
  struct Impl;
  explicit ObjectDetector(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspd

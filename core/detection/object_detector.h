#pragma once
// A CNN object detector (YOLO family) on OpenCV's DNN module: darknet
// (.cfg + .weights) or ONNX models, class names from a text file (one per
// line), resize or letterbox to the network input, per-class NMS. Boxes come
// back in the input image's pixels, clipped to it. OpenCV stays in the .cc.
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
  int input_width_px = 0;   // 0 = from the .cfg (darknet) or 320
  int input_height_px = 0;
  bool letterbox = false;            // keep the aspect ratio, pad with grey
  float confidence_threshold = 0.25f;  // objectness x class score
  float nms_iou_threshold = 0.45f;
  int threads = 1;  // OpenCV DNN threads used by Detect
};

struct Detection {
  int class_id = 0;
  std::string label;
  float confidence = 0.0f;
  ImageBox box;  // pixels of the input image, non-empty, inside it
};

class ObjectDetector {
 public:
  // FAILED_PRECONDITION naming "detector.model_path" / "detector.config_path" /
  // "detector.names_path" for a missing or unreadable file, a network OpenCV
  // cannot load, or a names file whose count does not match the network's
  // classes; INVALID_ARGUMENT for thresholds outside [0, 1] or a negative size.
  static Result<std::unique_ptr<ObjectDetector>> Load(const DetectorConfig& config);
  ~ObjectDetector();

  // Detections sorted by decreasing confidence. INVALID_ARGUMENT naming
  // `field` for an empty image or one whose buffer does not match its size.
  Result<std::vector<Detection>> Detect(const ColorImage& image,
                                        const std::string& field = "color") const;

  const std::vector<std::string>& class_names() const;
  // The class id of `name` (exact, case-sensitive), or std::nullopt.
  std::optional<int> ClassId(std::string_view name) const;
  const DetectorConfig& config() const;

 private:
  struct Impl;
  explicit ObjectDetector(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspd

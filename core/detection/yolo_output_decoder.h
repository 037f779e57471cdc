#pragma once
// Decoding of YOLO output rows (cx, cy, w, h, objectness, class scores...)
// into image-pixel boxes, and the per-class non-maximum suppression after it.
// Internal to core/detection; plain types so it is testable without a network.
// Thread-safe (pure functions).

#include <vector>

#include "core/common/geometry.h"

namespace graspd::detection_internal {

// How the network input was made from the image: network px =
// image px * scale + pad (per axis). Resize stretches each axis to the
// network size; letterbox scales both by the same factor and centres the
// image on grey padding.
struct InputMapping {
  int image_width_px = 0, image_height_px = 0;
  int network_width_px = 0, network_height_px = 0;
  float scale_x = 1.0f, scale_y = 1.0f;
  int pad_x_px = 0, pad_y_px = 0;                   // left / top padding in network px
  int resized_width_px = 0, resized_height_px = 0;  // the image inside the network input
};
InputMapping ResizeMapping(int image_width_px, int image_height_px, int network_width_px,
                           int network_height_px);
InputMapping LetterboxMapping(int image_width_px, int image_height_px, int network_width_px,
                              int network_height_px);

enum class BoxUnits {
  kNormalized,     // fractions of the network input (OpenCV's darknet region layer)
  kNetworkPixels,  // pixels of the network input (common ONNX exports)
  kAuto,           // normalized when every centre lies in [0, 1], else network pixels
};

struct DecodeOptions {
  // OpenCV's darknet region layer writes objectness x class probability into
  // the class columns (and zeroes products below the layer's threshold, 0.2 by
  // default), so the product must not be taken twice. ONNX exports keep the raw
  // class probability: confidence = objectness x class score.
  bool class_scores_include_objectness = false;
  BoxUnits units = BoxUnits::kNormalized;
  float confidence_threshold = 0.25f;
};

// Row-major float rows, `cols` >= 6 (4 box values, objectness, >= 1 class).
struct YoloRows {
  const float* data = nullptr;
  int rows = 0;
  int cols = 0;
};

struct Candidate {
  int class_id = 0;
  float confidence = 0.0f;
  ImageBox box;  // image pixels, clipped, non-empty
};

// Appends one candidate per row whose best class reaches the threshold; rows
// with non-finite values or boxes that vanish after clipping are skipped.
void DecodeYoloRows(const YoloRows& rows, const DecodeOptions& options, const InputMapping& mapping,
                    std::vector<Candidate>& out);

// Non-maximum suppression within each class (cv::dnn::NMSBoxes); the kept
// candidates sorted by decreasing confidence (ties: class id, then box).
std::vector<Candidate> SuppressPerClass(const std::vector<Candidate>& candidates,
                                        float iou_threshold);

}  // namespace graspd::detection_internal

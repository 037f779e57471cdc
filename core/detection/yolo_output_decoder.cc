// YOLO row decoding, network-to-image box mapping and per-class NMS.
#include "core/detection/yolo_output_decoder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

namespace graspd::detection_internal {
namespace {

bool AllFinite(const float* row, int cols) {
  for (int i = 0; i < cols; ++i) {
    if (!std::isfinite(row[i])) return false;
  }
  return true;
}

bool CentresLookNormalized(const YoloRows& rows) {
  for (int r = 0; r < rows.rows; ++r) {
    const float* row = rows.data + static_cast<std::ptrdiff_t>(r) * rows.cols;
    if (!(row[0] >= 0.0f && row[0] <= 1.0f && row[1] >= 0.0f && row[1] <= 1.0f)) return false;
  }
  return true;
}

}  // namespace

InputMapping ResizeMapping(int image_width_px, int image_height_px, int network_width_px,
                           int network_height_px) {
  InputMapping m;
  m.image_width_px = image_width_px;
  m.image_height_px = image_height_px;
  m.network_width_px = network_width_px;
  m.network_height_px = network_height_px;
  m.scale_x = static_cast<float>(network_width_px) / static_cast<float>(image_width_px);
  m.scale_y = static_cast<float>(network_height_px) / static_cast<float>(image_height_px);
  m.resized_width_px = network_width_px;
  m.resized_height_px = network_height_px;
  return m;
}

InputMapping LetterboxMapping(int image_width_px, int image_height_px, int network_width_px,
                              int network_height_px) {
  InputMapping m;
  m.image_width_px = image_width_px;
  m.image_height_px = image_height_px;
  m.network_width_px = network_width_px;
  m.network_height_px = network_height_px;
  const float scale =
      std::min(static_cast<float>(network_width_px) / static_cast<float>(image_width_px),
               static_cast<float>(network_height_px) / static_cast<float>(image_height_px));
  m.resized_width_px =
      std::clamp(static_cast<int>(std::lround(static_cast<float>(image_width_px) * scale)), 1,
                 network_width_px);
  m.resized_height_px =
      std::clamp(static_cast<int>(std::lround(static_cast<float>(image_height_px) * scale)), 1,
                 network_height_px);
  // The exact per-axis factor of the resize actually done, not the rounded-away one.
  m.scale_x = static_cast<float>(m.resized_width_px) / static_cast<float>(image_width_px);
  m.scale_y = static_cast<float>(m.resized_height_px) / static_cast<float>(image_height_px);
  m.pad_x_px = (network_width_px - m.resized_width_px) / 2;
  m.pad_y_px = (network_height_px - m.resized_height_px) / 2;
  return m;
}

void DecodeYoloRows(const YoloRows& rows, const DecodeOptions& options, const InputMapping& mapping,
                    std::vector<Candidate>& out) {
  if (rows.data == nullptr || rows.cols < 6) return;
  bool normalized = options.units == BoxUnits::kNormalized;
  if (options.units == BoxUnits::kAuto) normalized = CentresLookNormalized(rows);
  const float unit_x = normalized ? static_cast<float>(mapping.network_width_px) : 1.0f;
  const float unit_y = normalized ? static_cast<float>(mapping.network_height_px) : 1.0f;
  const int classes = rows.cols - 5;
  for (int r = 0; r < rows.rows; ++r) {
    const float* row = rows.data + static_cast<std::ptrdiff_t>(r) * rows.cols;
    if (!AllFinite(row, rows.cols)) continue;
    const float* scores = row + 5;
    const int best = static_cast<int>(std::max_element(scores, scores + classes) - scores);
    const float confidence =
        options.class_scores_include_objectness ? scores[best] : row[4] * scores[best];
    if (!(confidence >= options.confidence_threshold) || confidence <= 0.0f) continue;
    // Network px → image px, then outward to whole pixels so the box covers
    // the predicted extent, then clipped to the image.
    const float cx = (row[0] * unit_x - static_cast<float>(mapping.pad_x_px)) / mapping.scale_x;
    const float cy = (row[1] * unit_y - static_cast<float>(mapping.pad_y_px)) / mapping.scale_y;
    const float half_w = 0.5f * std::abs(row[2]) * unit_x / mapping.scale_x;
    const float half_h = 0.5f * std::abs(row[3]) * unit_y / mapping.scale_y;
    const float w = static_cast<float>(mapping.image_width_px);
    const float h = static_cast<float>(mapping.image_height_px);
    const int x0 = static_cast<int>(std::floor(std::clamp(cx - half_w, 0.0f, w)));
    const int y0 = static_cast<int>(std::floor(std::clamp(cy - half_h, 0.0f, h)));
    const int x1 = static_cast<int>(std::ceil(std::clamp(cx + half_w, 0.0f, w)));
    const int y1 = static_cast<int>(std::ceil(std::clamp(cy + half_h, 0.0f, h)));
    if (x1 <= x0 || y1 <= y0) continue;
    out.push_back(Candidate{best, confidence, ImageBox{x0, y0, x1 - x0, y1 - y0}});
  }
}

std::vector<Candidate> SuppressPerClass(const std::vector<Candidate>& candidates,
                                        float iou_threshold) {
  std::map<int, std::vector<int>> by_class;
  for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
    by_class[candidates[static_cast<std::size_t>(i)].class_id].push_back(i);
  }
  std::vector<Candidate> kept;
  for (const auto& [class_id, members] : by_class) {
    std::vector<cv::Rect> boxes;
    std::vector<float> scores;
    boxes.reserve(members.size());
    scores.reserve(members.size());
    for (const int i : members) {
      const Candidate& c = candidates[static_cast<std::size_t>(i)];
      boxes.emplace_back(c.box.x, c.box.y, c.box.width, c.box.height);
      scores.push_back(c.confidence);
    }
    std::vector<int> survivors;
    // Candidates are already above the confidence threshold: 0 keeps them all.
    cv::dnn::NMSBoxes(boxes, scores, 0.0f, iou_threshold, survivors);
    for (const int s : survivors) {
      kept.push_back(candidates[static_cast<std::size_t>(members[static_cast<std::size_t>(s)])]);
    }
  }
  std::sort(kept.begin(), kept.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(b.confidence, a.class_id, a.box.y, a.box.x) <
           std::tie(a.confidence, b.class_id, b.box.y, b.box.x);
  });
  return kept;
}

}  // namespace graspd::detection_internal

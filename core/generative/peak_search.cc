#include "core/generative/peak_search.h"

#include <algorithm>
#include <cstdlib>
#include <limits>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace graspd {

std::vector<Peak> FindPeaks(const MapView& map, const ImageBox& box,
                            const PeakSearchOptions& options) {
  std::vector<Peak> peaks;
  if (map.data == nullptr || map.width <= 0 || map.height <= 0 || options.max_peaks == 0) {
    return peaks;
  }
  const int d = std::max(0, options.min_distance_px);
  const int border = options.exclude_border_px < 0 ? d : options.exclude_border_px;
  // Candidates: the box, clipped to the map minus its excluded border.
  const int u0 = std::max(box.x, border), v0 = std::max(box.y, border);
  const int u1 = std::min(box.x + box.width, map.width - border);
  const int v1 = std::min(box.y + box.height, map.height - border);
  if (u0 >= u1 || v0 >= v1) return peaks;
  // The window maximum over the box grown by d: neighbours outside the box
  // count, pixels outside the map do not.
  const int wu0 = std::max(0, u0 - d), wv0 = std::max(0, v0 - d);
  const int wu1 = std::min(map.width, u1 + d), wv1 = std::min(map.height, v1 + d);
  const cv::Mat whole(map.height, map.width, CV_32F, const_cast<float*>(map.data),
                      map.row_stride * sizeof(float));
  const cv::Mat window = whole(cv::Rect(wu0, wv0, wu1 - wu0, wv1 - wv0));
  cv::Mat maxima;
  cv::dilate(window, maxima,
             cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * d + 1, 2 * d + 1)),
             cv::Point(-1, -1), 1, cv::BORDER_CONSTANT | cv::BORDER_ISOLATED,
             cv::Scalar(-std::numeric_limits<float>::infinity()));
  for (int v = v0; v < v1; ++v) {
    const float* q = whole.ptr<float>(v);
    const float* m = maxima.ptr<float>(v - wv0);
    for (int u = u0; u < u1; ++u) {
      if (q[u] > options.threshold && q[u] >= m[u - wu0]) peaks.push_back({u, v, q[u]});
    }
  }
  std::stable_sort(peaks.begin(), peaks.end(),
                   [](const Peak& a, const Peak& b) { return a.value > b.value; });
  std::vector<Peak> kept;
  for (const Peak& p : peaks) {
    bool far = true;
    for (const Peak& k : kept) {
      if (std::max(std::abs(p.u - k.u), std::abs(p.v - k.v)) <= d) {
        far = false;
        break;
      }
    }
    if (!far) continue;
    kept.push_back(p);
    if (kept.size() == options.max_peaks) break;
  }
  return kept;
}

}  // namespace graspd

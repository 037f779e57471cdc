#include "core/generative/depth_cv.h"

#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

namespace graspd::generative_internal {

cv::Mat DepthMat(const DepthImage& depth) {
  return cv::Mat(static_cast<int>(depth.height_px), static_cast<int>(depth.width_px), CV_32F,
                 const_cast<float*>(depth.depth_m.data()));
}

cv::Mat ColourMat(const ColorImage& colour) {
  return cv::Mat(static_cast<int>(colour.height_px), static_cast<int>(colour.width_px), CV_8UC3,
                 const_cast<std::uint8_t*>(colour.rgb.data()));
}

cv::Mat InpaintDepthHoles(const cv::Mat& depth_m) {
  cv::Mat out = depth_m.clone();
  cv::Mat holes(out.size(), CV_8U, cv::Scalar(0));
  int count = 0;
  float max_abs = 0;
  for (int v = 0; v < out.rows; ++v) {
    float* z = out.ptr<float>(v);
    std::uint8_t* m = holes.ptr<std::uint8_t>(v);
    for (int u = 0; u < out.cols; ++u) {
      if (!(std::isfinite(z[u]) && z[u] > 0)) {
        z[u] = 0;
        m[u] = 1;
        ++count;
      } else if (z[u] > max_abs) {
        max_abs = z[u];
      }
    }
  }
  if (count == 0 || max_abs <= 0) return out;
  // Pad so holes on the edge are filled from inside, and work on [0, 1] as
  // the papers' depth inpainting does.
  cv::Mat padded, padded_mask, filled;
  cv::copyMakeBorder(out / max_abs, padded, 1, 1, 1, 1, cv::BORDER_DEFAULT);
  cv::copyMakeBorder(holes, padded_mask, 1, 1, 1, 1, cv::BORDER_DEFAULT);
  cv::inpaint(padded, padded_mask, filled, 1, cv::INPAINT_NS);
  return filled(cv::Rect(1, 1, out.cols, out.rows)) * max_abs;
}

cv::Mat ResizeTo(const cv::Mat& image, cv::Size size) {
  if (image.size() == size) return image.clone();
  cv::Mat out;
  const bool shrink = size.width < image.cols || size.height < image.rows;
  cv::resize(image, out, size, 0, 0, shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
  return out;
}

}  // namespace graspd::generative_internal

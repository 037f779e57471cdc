#pragma once
// Internal (OpenCV in the interface): depth pre-processing shared by the depth
// planners. Not installed; include only from core/generative .cc files.

#include <opencv2/core.hpp>

#include "core/common/geometry.h"
#include "core/io/rgbd_image.h"

namespace graspd::generative_internal {

// A CV_32F header over the request's depth (no copy).
cv::Mat DepthMat(const DepthImage& depth);
// A CV_8UC3 (RGB) header over the colour (no copy).
cv::Mat ColourMat(const ColorImage& colour);
inline cv::Rect ToRect(const ImageBox& b) { return cv::Rect(b.x, b.y, b.width, b.height); }

// A copy of `depth` with the holes (NaN, <= 0) filled by cv::inpaint
// (Navier–Stokes, radius 1, as the generative-grasping papers do); unchanged
// when there are none.
cv::Mat InpaintDepthHoles(const cv::Mat& depth_m);

// Resizes to `size`: INTER_AREA when shrinking, INTER_LINEAR otherwise.
cv::Mat ResizeTo(const cv::Mat& image, cv::Size size);

}  // namespace graspd::generative_internal

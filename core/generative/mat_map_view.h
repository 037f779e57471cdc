#pragma once
// A MapView of a single-channel CV_32F cv::Mat (a planner's quality, angle or width map). The view
// borrows the Mat's pixels: the Mat must outlive it and keep its size.

#include <opencv2/core.hpp>

#include "core/generative/map_view.h"

namespace graspd::generative_internal {

inline MapView ViewOfFloatMat(const cv::Mat& m) {
  return MapView{m.ptr<float>(0), m.cols, m.rows, m.step1()};
}

}  // namespace graspd::generative_internal

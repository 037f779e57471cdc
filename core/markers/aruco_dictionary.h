#pragma once
// Resolving a dictionary argument (a predefined name or a custom dictionary's
// FileStorage text) to an OpenCV aruco dictionary. Internal to core/markers:
// the one header here that names OpenCV types.

#include <string>

#include <opencv2/aruco/dictionary.hpp>

#include "core/common/result.h"

namespace graspd::markers_internal {

// INVALID_ARGUMENT naming "dictionary" for an unknown name, text that does not
// parse, or a custom dictionary whose counts or bit strings are inconsistent.
Result<cv::Ptr<cv::aruco::Dictionary>> ResolveDictionary(const std::string& dictionary);

}  // namespace graspd::markers_internal

#pragma once
// Finding a call's target in an RGB-D frame: the most confident detection of
// a detector class, or a fixed image box given by the caller. Shared by
// pipeline B over time and pipeline C (core/pipelines/detection,
// core/pipelines/generative). Thread-safe (the detector serialises its
// forward pass).

#include <optional>
#include <string>
#include <vector>

#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/detection/object_detector.h"
#include "core/io/rgbd_image.h"

namespace graspd {

struct TargetSpec {
  std::string class_name;             // a detector class, or
  std::optional<ImageBox> image_box;  // a fixed box
};

struct FoundTarget {
  std::optional<Detection> detection;  // empty: not seen in this frame
  std::vector<Detection> detections;   // everything the detector saw (class targets)
};

// A box target is "seen" when it lies inside the image (else INVALID_ARGUMENT
// naming `field`.image_box). A class target needs the colour image
// (INVALID_ARGUMENT naming `field`.class_name) and `detector` (non-null;
// callers check that when they accept the target).
Result<FoundTarget> FindTargetInFrame(const TargetSpec& target, const RgbdImages& images,
                                      const ObjectDetector* detector, const std::string& field);

}  // namespace graspd

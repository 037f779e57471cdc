#include "core/detection/target_in_frame.h"

namespace graspd {

Result<FoundTarget> FindTargetInFrame(const TargetSpec& target, const RgbdImages& images,
                                      const ObjectDetector* detector, const std::string& field) {
  FoundTarget found;
  if (target.image_box) {
    const ImageBox& b = *target.image_box;
    const auto w = static_cast<int>(images.intrinsics.width_px);
    const auto h = static_cast<int>(images.intrinsics.height_px);
    if (b.x < 0 || b.y < 0 || b.x + b.width > w || b.y + b.height > h) {
      return InvalidArgument(field + ".image_box",
                             "box " + std::to_string(b.x) + "," + std::to_string(b.y) + " " +
                                 std::to_string(b.width) + "x" + std::to_string(b.height) +
                                 " exceeds the " + std::to_string(w) + "x" + std::to_string(h) +
                                 " image");
    }
    Detection d;
    d.label = "target";
    d.confidence = 1.0f;
    d.box = b;
    found.detection = d;
    return found;
  }
  GRASPD_CHECK_MSG(detector != nullptr, "a class target needs a detector");
  if (!images.color) {
    return InvalidArgument(field + ".class_name",
                           "a class target needs the colour image of every frame");
  }
  Result<std::vector<Detection>> detections = detector->Detect(*images.color);
  if (!detections.ok()) return detections.error();
  found.detections = std::move(detections).value();
  for (const Detection& d : found.detections) {
    if (d.label == target.class_name) {
      found.detection = d;
      break;
    }
  }
  return found;
}

}  // namespace graspd

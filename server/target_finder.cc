#include "server/target_finder.h"

namespace graspd::server {

Result<TargetSpec> ConvertTargetSpec(const v1::Target& target, const PipelineModels& models,
                                     const std::string& field) {
  TargetSpec spec;
  switch (target.kind_case()) {
    case v1::Target::kClassName: {
      if (target.class_name().empty()) return InvalidArgument(field + ".class_name", "empty");
      Result<const ObjectDetector*> detector = RequireDetector(models);
      if (!detector.ok()) {
        Error e = detector.error();
        e.field = field + ".class_name";
        return e;
      }
      if (!(*detector)->ClassId(target.class_name())) {
        return InvalidArgument(field + ".class_name",
                               "'" + target.class_name() + "' is not one of the detector's " +
                                   std::to_string((*detector)->class_names().size()) + " classes");
      }
      spec.class_name = target.class_name();
      return spec;
    }
    case v1::Target::kImageBox: {
      const v1::ImageBox& b = target.image_box();
      if (b.width_px() <= 0 || b.height_px() <= 0) {
        return InvalidArgument(field + ".image_box", "width_px and height_px must be positive");
      }
      spec.image_box = ImageBox{b.x_px(), b.y_px(), b.width_px(), b.height_px()};
      return spec;
    }
    default:
      return InvalidArgument(field, "class_name or image_box is required");
  }
}

Result<FoundTarget> FindTargetInFrame(const TargetSpec& target, const RgbdImages& images,
                                      const PipelineModels& models, const std::string& field) {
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
  Result<const ObjectDetector*> detector = RequireDetector(models);
  if (!detector.ok()) return detector.error();
  if (!images.color) {
    return InvalidArgument(field + ".class_name",
                           "a class target needs the colour image of every frame");
  }
  Result<std::vector<Detection>> detections = (*detector)->Detect(*images.color);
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

}  // namespace graspd::server

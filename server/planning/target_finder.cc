#include "server/planning/target_finder.h"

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
  if (target.image_box) return graspd::FindTargetInFrame(target, images, nullptr, field);
  Result<const ObjectDetector*> detector = RequireDetector(models);
  if (!detector.ok()) return detector.error();
  return graspd::FindTargetInFrame(target, images, *detector, field);
}

}  // namespace graspd::server

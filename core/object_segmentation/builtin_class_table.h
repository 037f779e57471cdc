#pragma once
// Internal to core/object_segmentation: the text of
// config/coco_segmentation_methods.yaml, compiled in at configure time
// (builtin_class_table.cc.in), so an installed graspd needs no data file.

namespace graspd::internal {

extern const char* const kBuiltInClassTableYaml;
extern const char* const kBuiltInClassTableSource;  // "config/coco_segmentation_methods.yaml"

}  // namespace graspd::internal

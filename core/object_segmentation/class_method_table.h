#pragma once
// Which segmentation method suits which detector class: data, not code. The
// built-in table covers the 80 COCO classes and is compiled in from
// config/coco_segmentation_methods.yaml; a YAML file of the same layout
// (`default: <method>` and `classes: {<class>: <method>, ...}`) replaces or
// extends it, and single entries can be overridden (per config or request).
// Immutable after construction; thread-safe to share.

#include <map>
#include <string>
#include <string_view>

#include "core/common/result.h"
#include "core/object_segmentation/object_segmenter.h"

namespace graspd {

class ClassMethodTable {
 public:
  // The compiled-in COCO table (parsed once, on first use).
  static const ClassMethodTable& BuiltIn();
  // INVALID_ARGUMENT with field = `source` and a message naming the line and
  // key ("line 12: classes.dog: unknown segmentation method \"cylindre\" ...")
  // for YAML that does not parse, a top level that is not a map, an unknown
  // top-level key, a missing or non-map `classes`, a class listed twice, or
  // an unknown method name. `default` is optional (region_growing).
  static Result<ClassMethodTable> Parse(std::string_view yaml_text, const std::string& source);
  // Parse on the file's text; INVALID_ARGUMENT naming `path` when it cannot be read.
  static Result<ClassMethodTable> LoadFile(const std::string& path);

  // The method for `class_name` (exact, case-sensitive, as the detector's
  // names file spells it); the table's default for a class it lacks.
  SegmentationMethod MethodFor(std::string_view class_name) const;
  bool Contains(std::string_view class_name) const;
  // A copy with `overrides` applied on top (class → method).
  ClassMethodTable With(const std::map<std::string, SegmentationMethod>& overrides) const;

  const std::map<std::string, SegmentationMethod, std::less<>>& entries() const { return entries_; }
  SegmentationMethod default_method() const { return default_method_; }

 private:
  std::map<std::string, SegmentationMethod, std::less<>> entries_;
  SegmentationMethod default_method_ = SegmentationMethod::kRegionGrowing;
};

}  // namespace graspd

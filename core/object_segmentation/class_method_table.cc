#include "core/object_segmentation/class_method_table.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "core/object_segmentation/builtin_class_table.h"

namespace graspd {
namespace {

std::string AtLine(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? std::string() : "line " + std::to_string(mark.line + 1) + ": ";
}

std::string MethodList() {
  std::string out;
  for (const char* name : {"planar", "vertical_planar_handle", "horizontal_planar", "tabletop",
                           "cylinder", "sphere", "region_growing", "none"}) {
    out += out.empty() ? name : std::string(", ") + name;
  }
  return out;
}

Result<SegmentationMethod> ParseMethodNode(const YAML::Node& node, const std::string& key,
                                           const std::string& source) {
  if (!node.IsScalar()) {
    return InvalidArgument(source, AtLine(node) + key + ": expected a method name");
  }
  const std::string name = node.Scalar();
  const std::optional<SegmentationMethod> method = ParseSegmentationMethod(name);
  if (!method) {
    return InvalidArgument(source, AtLine(node) + key + ": unknown segmentation method \"" + name +
                                       "\" (expected one of " + MethodList() + ")");
  }
  return *method;
}

}  // namespace

const ClassMethodTable& ClassMethodTable::BuiltIn() {
  static const ClassMethodTable table = [] {
    Result<ClassMethodTable> parsed =
        Parse(internal::kBuiltInClassTableYaml, internal::kBuiltInClassTableSource);
    GRASPD_CHECK_MSG(parsed.ok(), "the compiled-in class → method table does not parse");
    return std::move(parsed).value();
  }();
  return table;
}

Result<ClassMethodTable> ClassMethodTable::Parse(std::string_view yaml_text,
                                                 const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    return InvalidArgument(source, "line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) {
    return InvalidArgument(source, "expected a map with `default` and `classes`");
  }
  ClassMethodTable table;
  try {
    bool has_classes = false;
    for (const auto& item : root) {
      const std::string key = item.first.IsScalar() ? item.first.Scalar() : std::string();
      if (key == "default") {
        Result<SegmentationMethod> method = ParseMethodNode(item.second, key, source);
        if (!method.ok()) return method.error();
        table.default_method_ = *method;
      } else if (key == "classes") {
        if (!item.second.IsMap()) {
          return InvalidArgument(source, AtLine(item.second) +
                                             "classes: expected a map of "
                                             "class name → method");
        }
        has_classes = true;
        for (const auto& entry : item.second) {
          if (!entry.first.IsScalar() || entry.first.Scalar().empty()) {
            return InvalidArgument(source, AtLine(entry.first) +
                                               "classes: a class name must be "
                                               "a non-empty string");
          }
          const std::string name = entry.first.Scalar();
          Result<SegmentationMethod> method =
              ParseMethodNode(entry.second, "classes." + name, source);
          if (!method.ok()) return method.error();
          if (!table.entries_.emplace(name, *method).second) {
            return InvalidArgument(source,
                                   AtLine(entry.first) + "classes." + name + ": listed twice");
          }
        }
      } else {
        return InvalidArgument(
            source, AtLine(item.first) + "unknown key \"" + key + "\" (expected default, classes)");
      }
    }
    if (!has_classes) return InvalidArgument(source, "missing the `classes` map");
  } catch (const YAML::Exception& e) {
    return InvalidArgument(source, "line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return table;
}

Result<ClassMethodTable> ClassMethodTable::LoadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return InvalidArgument(path, "cannot open the class → method table");
  std::ostringstream text;
  text << in.rdbuf();
  return Parse(text.str(), path);
}

SegmentationMethod ClassMethodTable::MethodFor(std::string_view class_name) const {
  const auto it = entries_.find(class_name);
  return it == entries_.end() ? default_method_ : it->second;
}

bool ClassMethodTable::Contains(std::string_view class_name) const {
  return entries_.find(class_name) != entries_.end();
}

ClassMethodTable ClassMethodTable::With(
    const std::map<std::string, SegmentationMethod>& overrides) const {
  ClassMethodTable out = *this;
  for (const auto& [name, method] : overrides) out.entries_[name] = method;
  return out;
}

}  // namespace graspd

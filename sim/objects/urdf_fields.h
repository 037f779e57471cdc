#pragma once
// The few fields of a single-link URDF (model.urdf of an object folder) that the benchmark uses.
// A tag scanner, not an XML parser: it reads the attribute values of <mass>, <lateral_friction>
// and the <mesh filename> inside <visual> and <collision>. Errors name the file and the element.

#include <optional>
#include <string>
#include <string_view>

#include "core/common/result.h"

namespace graspd::sim {

struct UrdfFields {
  double mass_kg = 0.0;
  std::optional<double> lateral_friction;
  std::string visual_mesh;     // relative to the URDF's folder; "" = none
  std::string collision_mesh;  // relative to the URDF's folder
};

Result<UrdfFields> ParseUrdfFields(std::string_view text, const std::string& file);

}  // namespace graspd::sim

#include "core/grasp/gripper.h"

#include <cmath>

namespace graspd {
namespace {
MaybeError Positive(double v, const std::string& field) {
  if (!std::isfinite(v)) return InvalidArgument(field, "must be finite");
  if (v <= 0) return InvalidArgument(field, "must be positive");
  return std::nullopt;
}
MaybeError NonNegative(double v, const std::string& field) {
  if (!std::isfinite(v)) return InvalidArgument(field, "must be finite");
  if (v < 0) return InvalidArgument(field, "must not be negative");
  return std::nullopt;
}
}  // namespace

MaybeError ValidateGripper(const Gripper& g, const std::string& p) {
  for (auto [v, name] : {std::pair{g.max_opening_m, "max_opening_m"},
                         {g.finger_depth_m, "finger_depth_m"},
                         {g.finger_width_m, "finger_width_m"},
                         {g.finger_thickness_m, "finger_thickness_m"},
                         {g.max_force_n, "max_force_n"}}) {
    if (auto e = Positive(v, p + "." + name)) return e;
  }
  for (auto [v, name] :
       {std::pair{g.min_opening_m, "min_opening_m"}, {g.opening_margin_m, "opening_margin_m"}}) {
    if (auto e = NonNegative(v, p + "." + name)) return e;
  }
  if (g.min_opening_m >= g.max_opening_m) {
    return InvalidArgument(p + ".min_opening_m", "must be below max_opening_m");
  }
  return std::nullopt;
}

}  // namespace graspd

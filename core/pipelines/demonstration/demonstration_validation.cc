#include "core/pipelines/demonstration/demonstration_validation.h"

#include <cmath>
#include <set>
#include <sstream>

namespace graspd::demonstration_internal {
namespace {

// Shortest text that names the time as given ("1.2", not "1.200000").
std::string TimeText(double t) {
  std::ostringstream out;
  out.precision(15);
  out << t;
  return out.str();
}

// Rigid: finite, orthonormal rotation with det +1 (within round-off of
// rotations computed from Rodrigues vectors, quaternions or Euler angles).
bool IsRigid(const Pose& X) {
  if (!X.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = X.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-5 &&
         R.determinant() > 0.0;
}

MaybeError CheckNames(const std::vector<std::string>& names, const std::string& what,
                      const std::string& suffix) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string field = what + "[" + std::to_string(i) + "]" + suffix;
    if (names[i].empty()) return InvalidArgument(field, "empty name");
    if (!seen.insert(names[i]).second) {
      return InvalidArgument(field, "duplicate name '" + names[i] + "'");
    }
  }
  return std::nullopt;
}

}  // namespace

MaybeError ValidateSetup(const std::vector<DemonstrationPart>& parts,
                         const std::vector<std::string>& finger_names,
                         const DemonstrationConfig& config) {
  if (parts.empty()) return InvalidArgument("parts", "at least one part is needed");
  std::vector<std::string> part_names;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string field = "parts[" + std::to_string(i) + "]";
    part_names.push_back(parts[i].name);
    if (parts[i].p_PM.empty()) return InvalidArgument(field + ".p_PM", "no model points");
    if (parts[i].p_PM.size() >= 0xffffffffu) {
      return InvalidArgument(field + ".p_PM", "too many model points");
    }
    for (std::size_t k = 0; k < parts[i].p_PM.size(); ++k) {
      if (!parts[i].p_PM[k].allFinite()) {
        return InvalidArgument(field + ".p_PM", "point " + std::to_string(k) + " is not finite");
      }
    }
    if (!(parts[i].surface_area_m2 >= 0.0) || !std::isfinite(parts[i].surface_area_m2)) {
      return InvalidArgument(field + ".surface_area_m2", "must be finite and >= 0");
    }
  }
  if (MaybeError e = CheckNames(part_names, "parts", ".name")) return e;
  if (MaybeError e = CheckNames(finger_names, "finger_names", "")) return e;
  if (!(config.grasp_radius_m > 0.0) || !std::isfinite(config.grasp_radius_m)) {
    return InvalidArgument("config.grasp_radius_m", "must be positive and finite");
  }
  if (!(config.contact_radius_m > 0.0) || !std::isfinite(config.contact_radius_m)) {
    return InvalidArgument("config.contact_radius_m", "must be positive and finite");
  }
  return std::nullopt;
}

MaybeError ValidateFrame(double t_s, std::optional<double> previous_t_s, std::size_t num_parts,
                         std::size_t num_fingers, const std::vector<std::optional<Pose>>& X_CP,
                         const std::optional<std::vector<Eigen::Vector3d>>& p_CF) {
  if (!std::isfinite(t_s)) return InvalidArgument("frames.t_s", "not finite");
  if (previous_t_s && t_s < *previous_t_s) {
    return InvalidArgument("frames.t_s",
                           TimeText(t_s) + " before previous " + TimeText(*previous_t_s));
  }
  if (X_CP.size() != num_parts) {
    return InvalidArgument("frames.X_CP", std::to_string(X_CP.size()) + " poses for " +
                                              std::to_string(num_parts) + " parts");
  }
  for (std::size_t i = 0; i < X_CP.size(); ++i) {
    if (X_CP[i] && !IsRigid(*X_CP[i])) {
      return InvalidArgument("frames.X_CP[" + std::to_string(i) + "]",
                             "not a finite rigid transform");
    }
  }
  if (p_CF) {
    if (p_CF->size() != num_fingers) {
      return InvalidArgument("frames.p_CF", std::to_string(p_CF->size()) + " fingertips for " +
                                                std::to_string(num_fingers) + " fingers");
    }
    for (std::size_t j = 0; j < p_CF->size(); ++j) {
      if (!(*p_CF)[j].allFinite()) {
        return InvalidArgument("frames.p_CF[" + std::to_string(j) + "]", "not finite");
      }
    }
  }
  return std::nullopt;
}

}  // namespace graspd::demonstration_internal

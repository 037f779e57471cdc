// SegmentationMethod names and SegmentationConfig validation.
#include <cmath>
#include <string>

#include "core/object_segmentation/object_segmenter.h"

namespace graspd {
namespace {

constexpr SegmentationMethod kAllMethods[] = {
    SegmentationMethod::kPlanar,           SegmentationMethod::kVerticalPlanarWithHandle,
    SegmentationMethod::kHorizontalPlanar, SegmentationMethod::kTabletop,
    SegmentationMethod::kCylinder,         SegmentationMethod::kSphere,
    SegmentationMethod::kRegionGrowing,    SegmentationMethod::kNone,
};

Error ConfigError(const char* key, const std::string& why) {
  return InvalidArgument(std::string("segmentation.") + key, why);
}

MaybeError RequirePositive(const char* key, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    return ConfigError(key, "must be a finite number > 0, got " + std::to_string(value));
  }
  return std::nullopt;
}

MaybeError RequireNonNegative(const char* key, double value) {
  if (!std::isfinite(value) || value < 0.0) {
    return ConfigError(key, "must be a finite number >= 0, got " + std::to_string(value));
  }
  return std::nullopt;
}

MaybeError RequireCount(const char* key, int value) {
  if (value < 1) return ConfigError(key, "must be >= 1, got " + std::to_string(value));
  return std::nullopt;
}

}  // namespace

const char* SegmentationMethodName(SegmentationMethod method) {
  switch (method) {
    case SegmentationMethod::kPlanar:
      return "planar";
    case SegmentationMethod::kVerticalPlanarWithHandle:
      return "vertical_planar_handle";
    case SegmentationMethod::kHorizontalPlanar:
      return "horizontal_planar";
    case SegmentationMethod::kTabletop:
      return "tabletop";
    case SegmentationMethod::kCylinder:
      return "cylinder";
    case SegmentationMethod::kSphere:
      return "sphere";
    case SegmentationMethod::kRegionGrowing:
      return "region_growing";
    case SegmentationMethod::kNone:
      return "none";
  }
  return "unknown";
}

std::optional<SegmentationMethod> ParseSegmentationMethod(std::string_view name) {
  for (const SegmentationMethod method : kAllMethods) {
    if (name == SegmentationMethodName(method)) return method;
  }
  return std::nullopt;
}

MaybeError ValidateSegmentationConfig(const SegmentationConfig& c) {
  const std::pair<const char*, double> positive[] = {
      {"plane_distance_m", c.plane_distance_m},
      {"max_axis_tilt_deg", c.max_axis_tilt_deg},
      {"handle_max_distance_m", c.handle_max_distance_m},
      {"handle_cluster_tolerance_m", c.handle_cluster_tolerance_m},
      {"cylinder_distance_m", c.cylinder_distance_m},
      {"sphere_distance_m", c.sphere_distance_m},
      {"max_radius_m", c.max_radius_m},
      {"normal_radius_m", c.normal_radius_m},
      {"region_smoothness_deg", c.region_smoothness_deg},
      {"region_curvature", c.region_curvature},
  };
  for (const auto& [key, value] : positive) {
    if (auto e = RequirePositive(key, value)) return e;
  }
  const std::pair<const char*, double> non_negative[] = {
      {"voxel_size_m", c.voxel_size_m},
      {"handle_min_distance_m", c.handle_min_distance_m},
      {"min_radius_m", c.min_radius_m},
      {"support_clearance_m", c.support_clearance_m},
  };
  for (const auto& [key, value] : non_negative) {
    if (auto e = RequireNonNegative(key, value)) return e;
  }
  const std::pair<const char*, int> counts[] = {
      {"min_handle_points", c.min_handle_points}, {"region_neighbours", c.region_neighbours},
      {"min_region_points", c.min_region_points}, {"min_model_inliers", c.min_model_inliers},
      {"ransac_iterations", c.ransac_iterations},
  };
  for (const auto& [key, value] : counts) {
    if (auto e = RequireCount(key, value)) return e;
  }
  if (c.max_axis_tilt_deg >= 90.0) {
    return ConfigError("max_axis_tilt_deg",
                       "must be < 90, got " + std::to_string(c.max_axis_tilt_deg));
  }
  if (c.min_radius_m > c.max_radius_m) {
    return ConfigError("min_radius_m", "exceeds max_radius_m (" + std::to_string(c.min_radius_m) +
                                           " > " + std::to_string(c.max_radius_m) + ")");
  }
  if (c.handle_min_distance_m >= c.handle_max_distance_m) {
    return ConfigError("handle_min_distance_m",
                       "must be below handle_max_distance_m (" +
                           std::to_string(c.handle_min_distance_m) +
                           " >= " + std::to_string(c.handle_max_distance_m) + ")");
  }
  if (c.normal_distance_weight < 0.0 || c.normal_distance_weight > 1.0 ||
      !std::isfinite(c.normal_distance_weight)) {
    return ConfigError("normal_distance_weight",
                       "must be in [0, 1], got " + std::to_string(c.normal_distance_weight));
  }
  return std::nullopt;
}

}  // namespace graspd

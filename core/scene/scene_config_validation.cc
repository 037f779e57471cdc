// ValidateTabletopSceneConfig: every member a camera or a scene depends on.
#include <cmath>
#include <string>

#include "core/scene/synthetic_tabletop_scene.h"

namespace graspd {
namespace {

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

MaybeError ValidateTabletopSceneConfig(const TabletopSceneConfig& c) {
  if (c.width_px == 0 || c.width_px > 8192)
    return InvalidArgument("width_px", "must be in [1, 8192]");
  if (c.height_px == 0 || c.height_px > 8192) {
    return InvalidArgument("height_px", "must be in [1, 8192]");
  }
  if (!Positive(c.fx_px)) return InvalidArgument("fx_px", "must be finite and > 0");
  if (!Positive(c.fy_px)) return InvalidArgument("fy_px", "must be finite and > 0");
  if (!std::isfinite(c.cx_px)) return InvalidArgument("cx_px", "must be finite");
  if (!std::isfinite(c.cy_px)) return InvalidArgument("cy_px", "must be finite");
  if (!Positive(c.camera_distance_m)) {
    return InvalidArgument("camera_distance_m", "must be finite and > 0");
  }
  if (!(c.camera_elevation_deg > 0.0 && c.camera_elevation_deg <= 90.0)) {
    return InvalidArgument("camera_elevation_deg", "must be in (0, 90]");
  }
  if (!Positive(c.table_size_m.x()) || !Positive(c.table_size_m.y())) {
    return InvalidArgument("table_size_m", "both sides must be finite and > 0");
  }
  if (!(c.noise_sigma_at_1m_m >= 0.0 && std::isfinite(c.noise_sigma_at_1m_m))) {
    return InvalidArgument("noise_sigma_at_1m_m", "must be finite and >= 0");
  }
  if (!(c.dropout_probability >= 0.0 && c.dropout_probability < 1.0)) {
    return InvalidArgument("dropout_probability", "must be in [0, 1)");
  }
  for (std::size_t k = 0; k < c.objects.size(); ++k) {
    const SceneObjectSpec& o = c.objects[k];
    const std::string field = "objects[" + std::to_string(k) + "]";
    if (!Positive(o.size_m.x()) || !Positive(o.size_m.y()) || !Positive(o.size_m.z())) {
      return InvalidArgument(field + ".size_m", "every extent must be finite and > 0");
    }
    if (!std::isfinite(o.yaw_rad)) return InvalidArgument(field + ".yaw_rad", "must be finite");
    if (!std::isfinite(o.position_W.x()) || !std::isfinite(o.position_W.y()) ||
        std::abs(o.position_W.x()) > 0.5 * c.table_size_m.x() ||
        std::abs(o.position_W.y()) > 0.5 * c.table_size_m.y()) {
      return InvalidArgument(field + ".position_W", "must lie on the table");
    }
  }
  return std::nullopt;
}

}  // namespace graspd

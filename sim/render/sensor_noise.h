#pragma once
// Structured-light depth sensor model (Kinect v1 / RealSense-SR300 style) applied by DepthRenderer
// (depth_renderer.h) to each ideal ray hit, and the pure functions it is built from.
// Units: metres, pixels, degrees as the member names say. Depth z is along the optical axis +z_C.
// All functions are pure and thread-safe.

#include <cstdint>
#include <limits>

#include "core/common/result.h"

namespace graspd::sim {

struct SensorNoiseModel {
  bool ideal = false;  // true: exact depth, no dropouts, no range limits (debugging and tests)
  // Axial (along z_C) Gaussian noise: sigma(z) = base + quad * (z - ref)^2, i.e. about
  // 1.2 mm + 1.9 mm * (z - 0.4 m)^2 for a structured-light sensor.
  double axial_sigma_base_m = 0.0012;
  double axial_sigma_quad_m_per_m2 = 0.0019;
  double axial_sigma_ref_depth_m = 0.4;
  double baseline_m = 0.075;         // projector offset along +x_C from the camera centre, > 0
  double disparity_step_px = 0.125;  // disparity d = fx*b/z rounded to this step; 0 = no rounding
  double max_incidence_deg = 80.0;   // drop returns whose normal is farther than this from the ray
  bool projector_shadow = true;      // drop points the projector cannot see
  double min_range_m = 0.15, max_range_m = 3.0;  // outside [min, max]: no return
};

// std::nullopt when `m` is usable, else INVALID_ARGUMENT with field "noise.<member>": a
// non-finite or negative value, baseline_m <= 0, max_incidence_deg outside (0, 90],
// max_range_m <= min_range_m.
MaybeError ValidateSensorNoise(const SensorNoiseModel& m);

// Standard deviation (m) of the axial noise at depth z_m.
inline double AxialSigma(const SensorNoiseModel& m, double z_m) {
  const double dz_m = z_m - m.axial_sigma_ref_depth_m;
  return m.axial_sigma_base_m + m.axial_sigma_quad_m_per_m2 * dz_m * dz_m;
}

// z_m (> 0) quantized in disparity: d = fx*b/z rounded to disparity_step_px, returned as fx*b/d.
// The depth step therefore grows as z^2 (about z^2 * step / (fx*b)). Returns NaN where the rounded
// disparity is 0 (beyond the sensor's reach) or z_m <= 0; z_m unchanged when disparity_step_px
// is 0.
// (Inline: it runs once per pixel, and the renderer hoists fx*b/step out of its loop.)
inline double QuantizeDepth(const SensorNoiseModel& m, double fx_px, double z_m) {
  if (m.disparity_step_px <= 0.0) return z_m;
  if (!(z_m > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double fxb_over_step = fx_px * m.baseline_m / m.disparity_step_px;
  // Round half up by truncation (the disparity is positive): no libm call per pixel.
  const auto steps = static_cast<std::int64_t>(fxb_over_step / z_m + 0.5);
  if (steps <= 0) return std::numeric_limits<double>::quiet_NaN();
  return fxb_over_step / static_cast<double>(steps);
}

// A standard normal draw that depends only on (seed, index): splitmix64 of the pair feeds
// Box-Muller (float precision, |x| < 5.8). Counter-based, so pixels can be drawn in any order on
// any thread.
double StandardNormalAt(std::uint64_t seed, std::uint64_t index);

}  // namespace graspd::sim

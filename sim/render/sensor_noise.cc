#include "sim/render/sensor_noise.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

namespace graspd::sim {
namespace {

MaybeError CheckNonNegative(const char* member, double value) {
  if (!std::isfinite(value) || value < 0.0) {
    return InvalidArgument(std::string("noise.") + member,
                           "must be finite and >= 0, got " + std::to_string(value));
  }
  return std::nullopt;
}

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

MaybeError ValidateSensorNoise(const SensorNoiseModel& m) {
  const std::pair<const char*, double> non_negative[] = {
      {"axial_sigma_base_m", m.axial_sigma_base_m},
      {"axial_sigma_quad_m_per_m2", m.axial_sigma_quad_m_per_m2},
      {"axial_sigma_ref_depth_m", m.axial_sigma_ref_depth_m},
      {"baseline_m", m.baseline_m},
      {"disparity_step_px", m.disparity_step_px},
      {"max_incidence_deg", m.max_incidence_deg},
      {"min_range_m", m.min_range_m},
      {"max_range_m", m.max_range_m},
  };
  for (const auto& [member, value] : non_negative) {
    if (MaybeError error = CheckNonNegative(member, value)) return error;
  }
  if (m.baseline_m <= 0.0) return InvalidArgument("noise.baseline_m", "must be > 0");
  if (m.max_incidence_deg <= 0.0 || m.max_incidence_deg > 90.0) {
    return InvalidArgument("noise.max_incidence_deg", "must be in (0, 90]");
  }
  if (m.max_range_m <= m.min_range_m) {
    return InvalidArgument("noise.max_range_m", "must be > noise.min_range_m");
  }
  return std::nullopt;
}

double StandardNormalAt(std::uint64_t seed, std::uint64_t index) {
  const std::uint64_t h = SplitMix64(seed ^ SplitMix64(index));
  // Two 24-bit uniforms from one hash, Box-Muller in float (a sensor's noise needs no more; float
  // libm is several times faster on this per-pixel path). u1 in (0, 1] keeps the log finite and
  // bounds draws to |x| < 5.8.
  const float u1 = static_cast<float>((h >> 40) + 1) * 0x1.0p-24f;
  const float u2 = static_cast<float>(h & 0xFFFFFFu) * 0x1.0p-24f;
  return static_cast<double>(std::sqrt(-2.0f * std::log(u1)) *
                             std::cos(2.0f * std::numbers::pi_v<float> * u2));
}

}  // namespace graspd::sim

#include "sim/render/sensor_noise.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace graspd::sim {
namespace {

TEST(SensorNoise, DefaultModelIsValid) { EXPECT_FALSE(ValidateSensorNoise({}).has_value()); }

void ExpectInvalidField(const SensorNoiseModel& m, const std::string& field) {
  const MaybeError error = ValidateSensorNoise(m);
  ASSERT_TRUE(error.has_value()) << field;
  EXPECT_EQ(error->code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(error->field, field);
}

TEST(SensorNoise, ValidateNamesTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SensorNoiseModel m;
  m.axial_sigma_base_m = -0.001;
  ExpectInvalidField(m, "noise.axial_sigma_base_m");
  m = {};
  m.axial_sigma_quad_m_per_m2 = nan;
  ExpectInvalidField(m, "noise.axial_sigma_quad_m_per_m2");
  m = {};
  m.baseline_m = 0.0;
  ExpectInvalidField(m, "noise.baseline_m");
  m = {};
  m.disparity_step_px = std::numeric_limits<double>::infinity();
  ExpectInvalidField(m, "noise.disparity_step_px");
  m = {};
  m.max_incidence_deg = 95.0;
  ExpectInvalidField(m, "noise.max_incidence_deg");
  m = {};
  m.min_range_m = -1.0;
  ExpectInvalidField(m, "noise.min_range_m");
  m = {};
  m.max_range_m = 0.1;  // below min_range_m = 0.15
  ExpectInvalidField(m, "noise.max_range_m");
}

TEST(SensorNoise, AxialSigmaFollowsTheQuadraticModel) {
  const SensorNoiseModel m;
  EXPECT_NEAR(AxialSigma(m, 0.4), 0.0012, 1e-12);
  EXPECT_NEAR(AxialSigma(m, 1.4), 0.0012 + 0.0019, 1e-12);
  EXPECT_NEAR(AxialSigma(m, 0.6), 0.0012 + 0.0019 * 0.04, 1e-12);
}

// The depth step between neighbouring disparity levels around z (found by scanning).
double MeasuredDepthStep(const SensorNoiseModel& m, double fx_px, double z_m) {
  const double q0 = QuantizeDepth(m, fx_px, z_m);
  double z = z_m;
  while (QuantizeDepth(m, fx_px, z) == q0) z += 1e-6;
  return QuantizeDepth(m, fx_px, z) - q0;
}

TEST(SensorNoise, QuantizationStepGrowsAsDepthSquared) {
  const SensorNoiseModel m;
  const double fx_px = 540.0;
  for (const double z_m : {0.5, 1.0, 2.0}) {
    const double expected_m = z_m * z_m * m.disparity_step_px / (fx_px * m.baseline_m);
    EXPECT_NEAR(MeasuredDepthStep(m, fx_px, z_m), expected_m, 0.05 * expected_m) << z_m;
  }
  EXPECT_NEAR(MeasuredDepthStep(m, fx_px, 2.0) / MeasuredDepthStep(m, fx_px, 1.0), 4.0, 0.2);
}

TEST(SensorNoise, QuantizedDepthIsOnTheDisparityGrid) {
  const SensorNoiseModel m;
  const double fx_px = 540.0;
  for (double z_m = 0.2; z_m < 3.0; z_m += 0.0137) {
    const double q_m = QuantizeDepth(m, fx_px, z_m);
    const double disparity_px = fx_px * m.baseline_m / q_m;
    EXPECT_NEAR(disparity_px / m.disparity_step_px, std::round(disparity_px / m.disparity_step_px),
                1e-6);
    EXPECT_LE(std::abs(q_m - z_m), z_m * z_m * m.disparity_step_px / (fx_px * m.baseline_m));
  }
  SensorNoiseModel exact = m;
  exact.disparity_step_px = 0.0;
  EXPECT_EQ(QuantizeDepth(exact, fx_px, 0.6123), 0.6123);
}

TEST(SensorNoise, StandardNormalIsCounterBasedAndStandard) {
  EXPECT_EQ(StandardNormalAt(3, 17), StandardNormalAt(3, 17));
  EXPECT_NE(StandardNormalAt(3, 17), StandardNormalAt(4, 17));
  EXPECT_NE(StandardNormalAt(3, 17), StandardNormalAt(3, 18));
  const int n = 200000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = StandardNormalAt(99, static_cast<std::uint64_t>(i));
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sum_sq / n - mean * mean), 1.0, 0.01);
}

}  // namespace
}  // namespace graspd::sim

#pragma once
// Shared helpers for the core/io tests: exact cloud comparison (NaN equals
// NaN) and small synthetic clouds.

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/cloud/point_cloud.h"
#include "core/common/result.h"

namespace graspd::testing {

// Bit-for-bit equal, except that any NaN equals any NaN.
inline bool SameFloat(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}

inline ::testing::AssertionResult SameVector(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  for (int k = 0; k < 3; ++k) {
    if (!SameFloat(a[k], b[k])) {
      return ::testing::AssertionFailure()
             << "(" << a.transpose() << ") vs (" << b.transpose() << ") differ in axis " << k;
    }
  }
  return ::testing::AssertionSuccess();
}

inline void ExpectSameCloud(const PointCloud& expected, const PointCloud& actual) {
  ASSERT_EQ(expected.width, actual.width);
  ASSERT_EQ(expected.height, actual.height);
  ASSERT_EQ(expected.size(), actual.size());
  ASSERT_EQ(expected.colors.size(), actual.colors.size());
  ASSERT_EQ(expected.normals.size(), actual.normals.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_TRUE(SameVector(expected.points[i], actual.points[i])) << "point " << i;
    if (expected.has_colors()) {
      ASSERT_EQ(expected.colors[i], actual.colors[i]) << "colour " << i;
    }
    if (expected.has_normals()) {
      ASSERT_TRUE(SameVector(expected.normals[i], actual.normals[i])) << "normal " << i;
    }
  }
}

// A width x height cloud with varied values, some NaN points, and optional
// colours / normals.
inline PointCloud MakeTestCloud(std::uint32_t width, std::uint32_t height, bool colors,
                                bool normals) {
  PointCloud c;
  c.width = width;
  c.height = height;
  const std::size_t n = std::size_t{width} * height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < n; ++i) {
    const float f = static_cast<float>(i);
    c.points.emplace_back(0.1f * f - 1.0f / 3.0f, -2.5e-7f * f, 1.0f + f * 1e-3f);
    if (i % 5 == 3) c.points.back() = Eigen::Vector3f(nan, nan, nan);
    if (colors) {
      c.colors.push_back(Rgb{static_cast<std::uint8_t>(i * 37), static_cast<std::uint8_t>(255 - i),
                             static_cast<std::uint8_t>(i * 11 + 200)});
    }
    if (normals) c.normals.push_back(Eigen::Vector3f(std::sin(f), std::cos(f), 0.f).normalized());
  }
  return c;
}

template <typename T>
::testing::AssertionResult IsInvalidArgument(const Result<T>& r, const std::string& field) {
  if (r.ok()) return ::testing::AssertionFailure() << "succeeded, expected an error";
  if (r.error().code != ErrorCode::kInvalidArgument) {
    return ::testing::AssertionFailure() << "code " << ErrorCodeName(r.error().code);
  }
  if (r.error().field != field) {
    return ::testing::AssertionFailure() << "field '" << r.error().field << "', expected '" << field
                                         << "' (" << r.error().message << ")";
  }
  if (r.error().message.empty()) return ::testing::AssertionFailure() << "empty message";
  return ::testing::AssertionSuccess() << r.error().ToString();
}

}  // namespace graspd::testing

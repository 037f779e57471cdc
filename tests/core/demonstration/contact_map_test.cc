#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/demonstration/contact_map.h"

namespace graspd {
namespace {

TEST(ContactMapTest, MaximumMapsTo255AndZeroStaysZero) {
  const std::vector<float> v = {0, 1, 0, 2, 3, 0, 10};
  const std::vector<std::uint8_t> e = EqualizeCounts(v);
  ASSERT_EQ(e.size(), v.size());
  EXPECT_EQ(e[0], 0);
  EXPECT_EQ(e[2], 0);
  EXPECT_EQ(e[5], 0);
  EXPECT_EQ(e[6], 255);
  // CDF over the 4 positive values: 1/4, 2/4, 3/4, 4/4.
  EXPECT_EQ(e[1], 64);
  EXPECT_EQ(e[3], 128);
  EXPECT_EQ(e[4], 191);
}

TEST(ContactMapTest, KeepsOrderAndTiesAndSpreadsSkewedCounts) {
  // Counts clustered at the low end spread over the range after equalization.
  std::vector<float> v;
  for (int i = 0; i < 90; ++i) v.push_back(1.0f + 0.01f * i);
  for (int i = 0; i < 10; ++i) v.push_back(100.0f);
  const auto e = EqualizeCounts(v);
  for (std::size_t i = 1; i < v.size(); ++i) EXPECT_GE(e[i], e[i - 1]);
  EXPECT_EQ(e[95], e[99]);
  EXPECT_EQ(e[99], 255);
  EXPECT_GT(e[45], 100);  // linear scaling would give about 3
}

TEST(ContactMapTest, EveryTouchedPointStaysVisible) {
  std::vector<float> v(1000, 0.0f);
  for (int i = 0; i < 999; ++i) v[i] = 5.0f;
  v[999] = 0.5f;  // the single smallest positive value: CDF 1/1000
  const auto e = EqualizeCounts(v);
  EXPECT_EQ(e[999], 1);
  EXPECT_EQ(e[0], 255);
}

TEST(ContactMapTest, EmptyAllZeroNegativeAndNaN) {
  EXPECT_TRUE(EqualizeCounts({}).empty());
  EXPECT_EQ(EqualizeCounts({0, 0, 0}), (std::vector<std::uint8_t>{0, 0, 0}));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(EqualizeCounts({-1, nan, 2}), (std::vector<std::uint8_t>{0, 0, 255}));
  EXPECT_EQ(EqualizeCounts({7, 7}), (std::vector<std::uint8_t>{255, 255}));
}

}  // namespace
}  // namespace graspd

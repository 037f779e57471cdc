#include "core/generative/peak_search.h"

#include <gtest/gtest.h>

#include <vector>

namespace graspd {
namespace {

struct Map {
  int w, h;
  std::vector<float> v;
  Map(int width, int height) : w(width), h(height), v(std::size_t(width) * height, 0.f) {}
  float& at(int u, int r) { return v[std::size_t(r) * w + u]; }
  MapView view() const { return MapView{v.data(), w, h, std::size_t(w)}; }
};

PeakSearchOptions Opt(int d, float t, std::size_t n, int border = -1) {
  PeakSearchOptions o;
  o.min_distance_px = d;
  o.threshold = t;
  o.max_peaks = n;
  o.exclude_border_px = border;
  return o;
}

TEST(PeakSearchTest, FindsPeaksBestFirstAndSpaced) {
  Map m(100, 80);
  m.at(30, 30) = 0.9f;
  m.at(35, 30) = 0.8f;  // within 10 px of the first: not a peak
  m.at(70, 50) = 0.5f;
  m.at(60, 20) = 0.1f;  // below the threshold
  const auto peaks = FindPeaks(m.view(), ImageBox{0, 0, 100, 80}, Opt(10, 0.2f, 5));
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_EQ(peaks[0].u, 30);
  EXPECT_EQ(peaks[0].v, 30);
  EXPECT_FLOAT_EQ(peaks[0].value, 0.9f);
  EXPECT_EQ(peaks[1].u, 70);
  EXPECT_EQ(peaks[1].v, 50);
}

TEST(PeakSearchTest, BoxRestrictsCentresButNotWindows) {
  Map m(100, 80);
  m.at(30, 30) = 0.9f;
  m.at(40, 30) = 0.7f;
  // Box around (40,30) only: its window still sees the larger (30,30), so no peak.
  EXPECT_TRUE(FindPeaks(m.view(), ImageBox{36, 25, 10, 10}, Opt(12, 0.2f, 3)).empty());
  // With a small window it is a peak.
  const auto p = FindPeaks(m.view(), ImageBox{36, 25, 10, 10}, Opt(5, 0.2f, 3));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].u, 40);
}

TEST(PeakSearchTest, ExcludesTheBorderLikePeakLocalMax) {
  Map m(60, 60);
  m.at(3, 30) = 0.9f;
  EXPECT_TRUE(FindPeaks(m.view(), ImageBox{0, 0, 60, 60}, Opt(5, 0.2f, 1)).empty());
  EXPECT_EQ(FindPeaks(m.view(), ImageBox{0, 0, 60, 60}, Opt(5, 0.2f, 1, 0)).size(), 1u);
}

TEST(PeakSearchTest, EmptyInputsGiveNoPeaks) {
  Map m(10, 10);
  m.at(5, 5) = 1;
  EXPECT_TRUE(FindPeaks(MapView{}, ImageBox{0, 0, 10, 10}, Opt(1, 0, 1)).empty());
  EXPECT_TRUE(FindPeaks(m.view(), ImageBox{0, 0, 0, 0}, Opt(1, 0, 1)).empty());
  EXPECT_TRUE(FindPeaks(m.view(), ImageBox{50, 50, 10, 10}, Opt(1, 0, 1)).empty());
}

}  // namespace
}  // namespace graspd

#include "core/capture/knn_outlier_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace graspd {
namespace {

// Brute-force reference: for every finite point, the distances to its `k_max` nearest other finite
// points, ascending. Computed once per cloud so that several (k, eps) pairs share the O(n^2) pass.
struct BruteForceNeighbours {
  std::vector<std::uint32_t> finite;
  std::vector<std::vector<double>> nearest_m;  // nearest_m[n]: for finite[n]
};

BruteForceNeighbours FindBruteForceNeighbours(const std::vector<Eigen::Vector3f>& pts, int k_max) {
  BruteForceNeighbours out;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (pts[i].allFinite()) out.finite.push_back(static_cast<std::uint32_t>(i));
  }
  if (out.finite.size() < 2) return out;
  const std::size_t kk = std::min<std::size_t>(k_max, out.finite.size() - 1);
  std::vector<double> d2;
  for (std::uint32_t i : out.finite) {
    d2.clear();
    for (std::uint32_t j : out.finite) {
      if (i == j) continue;
      const Eigen::Vector3d d = pts[i].cast<double>() - pts[j].cast<double>();
      d2.push_back(d.x() * d.x() + d.y() * d.y() + d.z() * d.z());
    }
    std::partial_sort(d2.begin(), d2.begin() + static_cast<std::ptrdiff_t>(kk), d2.end());
    std::vector<double>& nearest = out.nearest_m.emplace_back(kk);
    for (std::size_t n = 0; n < kk; ++n) nearest[n] = std::sqrt(d2[n]);
  }
  return out;
}

// The points whose k nearest neighbours lie within `eps` on average.
std::vector<std::uint32_t> BruteForceKept(const BruteForceNeighbours& nb, int k, double eps) {
  std::vector<std::uint32_t> kept;
  for (std::size_t n = 0; n < nb.nearest_m.size(); ++n) {
    const std::size_t kk = std::min<std::size_t>(k, nb.nearest_m[n].size());
    double sum = 0;
    for (std::size_t m = 0; m < kk; ++m) sum += nb.nearest_m[n][m];
    if (sum <= eps * static_cast<double>(kk)) kept.push_back(nb.finite[n]);
  }
  return kept;
}

std::vector<std::uint32_t> BruteForceKept(const std::vector<Eigen::Vector3f>& pts, int k,
                                          double eps) {
  return BruteForceKept(FindBruteForceNeighbours(pts, k), k, eps);
}

// Clusters of dense points, uniform noise around them, exact duplicates and NaNs.
std::vector<Eigen::Vector3f> MixedCloud(unsigned seed, int clusters, int per_cluster, int noise) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> box(-0.2f, 0.2f);
  std::normal_distribution<float> spread(0.0f, 0.004f);
  std::vector<Eigen::Vector3f> pts;
  for (int c = 0; c < clusters; ++c) {
    const Eigen::Vector3f centre(box(rng), box(rng), box(rng));
    for (int i = 0; i < per_cluster; ++i) {
      pts.push_back(centre + Eigen::Vector3f(spread(rng), spread(rng), spread(rng)));
    }
  }
  for (int i = 0; i < noise; ++i) pts.emplace_back(box(rng), box(rng), box(rng));
  for (int i = 0; i < 20; ++i) pts.push_back(pts[rng() % pts.size()]);  // duplicates
  pts.push_back(pts.front());
  pts.push_back(pts.front());
  pts.emplace_back(std::numeric_limits<float>::quiet_NaN(), 0.f, 0.f);
  std::shuffle(pts.begin(), pts.end(), rng);
  return pts;
}

TEST(KnnOutlierFilterTest, MatchesBruteForceOnMixedClouds) {
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    const std::vector<Eigen::Vector3f> pts = MixedCloud(seed, 6, 300, 400);
    const BruteForceNeighbours reference = FindBruteForceNeighbours(pts, 10);
    for (double eps : {0.002, 0.005, 0.02}) {
      for (int k : {1, 4, 10}) {
        KnnOutlierOptions o;
        o.k = k;
        o.epsilon_m = eps;
        Result<KnnOutlierResult> r = RemoveKnnOutliers(pts, o);
        ASSERT_TRUE(r.ok());
        EXPECT_EQ(r->kept, BruteForceKept(reference, k, eps))
            << "seed " << seed << " eps " << eps << " k " << k;
        EXPECT_EQ(r->finite_points, pts.size() - 1);
        EXPECT_EQ(r->removed + r->kept.size(), r->finite_points);
      }
    }
  }
}

TEST(KnnOutlierFilterTest, MatchesBruteForceWithOtherCellSizesAndOneThread) {
  const std::vector<Eigen::Vector3f> pts = MixedCloud(11, 4, 400, 300);
  const KnnOutlierOptions defaults;
  const std::vector<std::uint32_t> expected = BruteForceKept(pts, defaults.k, defaults.epsilon_m);
  for (double cell : {0.001, 0.003, 0.05}) {
    KnnOutlierOptions o;
    o.cell_m = cell;
    o.threads = 1;
    Result<KnnOutlierResult> r = RemoveKnnOutliers(pts, o);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->kept, expected) << "cell " << cell;
  }
}

TEST(KnnOutlierFilterTest, UniformNoiseDropsSparsePoints) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 3000; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  KnnOutlierOptions o;
  o.epsilon_m = 0.05;  // noise spacing is ~0.07: some pass, most do not
  Result<KnnOutlierResult> r = RemoveKnnOutliers(pts, o);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->kept, BruteForceKept(pts, o.k, o.epsilon_m));
  EXPECT_GT(r->removed, 0u);
}

TEST(KnnOutlierFilterTest, KLargerThanTheCloudAveragesOverAllOthers) {
  const std::vector<Eigen::Vector3f> pts = {
      {0, 0, 0}, {0.001f, 0, 0}, {0, 0.001f, 0}, {0, 0, 0.001f}, {0.5f, 0, 0}};
  KnnOutlierOptions o;
  o.k = 50;
  o.epsilon_m = 0.13;  // cluster points: mean ~0.126; the far point: ~0.5
  Result<KnnOutlierResult> r = RemoveKnnOutliers(pts, o);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->kept, BruteForceKept(pts, 50, 0.13));
  EXPECT_EQ(r->kept, (std::vector<std::uint32_t>{0, 1, 2, 3}));
}

TEST(KnnOutlierFilterTest, AllDuplicatesAreKept) {
  const std::vector<Eigen::Vector3f> pts(30, Eigen::Vector3f(1, 2, 3));
  Result<KnnOutlierResult> r = RemoveKnnOutliers(pts, {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->kept.size(), 30u);
}

TEST(KnnOutlierFilterTest, LonePointAndEmptyCloud) {
  Result<KnnOutlierResult> one = RemoveKnnOutliers({Eigen::Vector3f(0, 0, 0)}, {});
  ASSERT_TRUE(one.ok());
  EXPECT_TRUE(one->kept.empty());
  EXPECT_EQ(one->removed, 1u);
  Result<KnnOutlierResult> none = RemoveKnnOutliers({}, {});
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->kept.empty());
}

TEST(KnnOutlierFilterTest, FarApartPointsDoNotHang) {
  // Two tight groups a kilometre apart: the grid coarsens, the answer stays exact.
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 15; ++i) pts.emplace_back(0.0005f * i, 0, 0);
  for (int i = 0; i < 15; ++i) pts.emplace_back(1000.f + 0.0005f * i, 0, 0);
  pts.emplace_back(-3000.f, 0, 0);
  KnnOutlierOptions o;
  Result<KnnOutlierResult> r = RemoveKnnOutliers(pts, o);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->kept, BruteForceKept(pts, o.k, o.epsilon_m));
  EXPECT_EQ(r->kept.size(), 30u);
}

TEST(KnnOutlierFilterTest, RejectsBadOptions) {
  KnnOutlierOptions o;
  o.k = 0;
  Result<KnnOutlierResult> r = RemoveKnnOutliers({}, o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().field, "cleaning.knn_k");
  o = {};
  o.epsilon_m = -1;
  r = RemoveKnnOutliers({}, o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().field, "cleaning.knn_epsilon_m");
  o = {};
  o.threads = 0;
  r = RemoveKnnOutliers({}, o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().field, "cleaning.threads");
}

}  // namespace
}  // namespace graspd

#include <random>

#include <gtest/gtest.h>

#include "core/mesh/point_kd_tree.h"

namespace graspd {
namespace {

std::vector<Eigen::Vector3f> RandomPoints(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Eigen::Vector3f> points(n);
  for (auto& p : points) p = {u(rng), u(rng), 0.3f * u(rng)};
  return points;
}

std::vector<std::uint32_t> BruteForce(const std::vector<Eigen::Vector3f>& points,
                                      const Eigen::Vector3f& q, float radius) {
  std::vector<std::uint32_t> found;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    if ((points[i] - q).squaredNorm() <= radius * radius) found.push_back(i);
  }
  return found;
}

TEST(PointKdTreeTest, RadiusSearchEqualsBruteForceOnRandomPoints) {
  for (std::uint32_t leaf_size : {1u, 4u, 16u}) {
    const auto points = RandomPoints(5000, leaf_size);
    const PointKdTree tree(points, leaf_size);
    ASSERT_EQ(tree.size(), points.size());
    const auto queries = RandomPoints(200, 100 + leaf_size);
    for (const auto& q : queries) {
      for (float radius : {0.0f, 0.02f, 0.1f, 0.5f, 3.0f}) {
        const auto expected = BruteForce(points, q, radius);
        EXPECT_EQ(tree.RadiusSearch(q, radius), expected);
        EXPECT_EQ(tree.AnyWithin(q, radius), !expected.empty());
      }
    }
  }
}

TEST(PointKdTreeTest, ReportsSquaredDistances) {
  const auto points = RandomPoints(1000, 9);
  const PointKdTree tree(points);
  const Eigen::Vector3f q(0.1f, -0.2f, 0.0f);
  tree.ForEachInRadius(q, 0.3f, [&](std::uint32_t i, float d2) {
    EXPECT_FLOAT_EQ(d2, (points[i] - q).squaredNorm());
  });
}

TEST(PointKdTreeTest, DuplicatesAndEmpty) {
  const std::vector<Eigen::Vector3f> same(100, Eigen::Vector3f(1, 2, 3));
  const PointKdTree tree(same, 4);
  EXPECT_EQ(tree.RadiusSearch({1, 2, 3}, 0.0f).size(), 100u);
  const PointKdTree empty(std::vector<Eigen::Vector3f>{});
  EXPECT_TRUE(empty.RadiusSearch({0, 0, 0}, 10.0f).empty());
  EXPECT_FALSE(empty.AnyWithin({0, 0, 0}, 10.0f));
}

}  // namespace
}  // namespace graspd

// Ranking of passing hands: order, near-duplicate removal (fingers swapped is
// the same grasp), the cap, and stable ties.
#include "core/antipodal/grasp_ranking.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace graspd {
namespace {

HandCandidate Hand(float score, const Eigen::Vector3f& p, const Eigen::Matrix3f& r) {
  HandCandidate c;
  c.R_FG = r;
  c.p_FG = p;
  c.score = score;
  return c;
}

TEST(GraspRanking, BestFirstWithoutNearDuplicates) {
  const Eigen::Matrix3f I = Eigen::Matrix3f::Identity();
  // The same hand with the fingers swapped: a half turn about the approach.
  const Eigen::Matrix3f swapped =
      Eigen::AngleAxisf(3.14159265f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3f turned =
      Eigen::AngleAxisf(3.14159265f / 2, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  const std::vector<HandCandidate> c{
      Hand(0.5f, {0, 0, 0}, I),             // 0
      Hand(0.9f, {0.002f, 0, 0}, I),        // 1: best
      Hand(0.8f, {0, 0.001f, 0}, swapped),  // 2: duplicate of 1
      Hand(0.7f, {0, 0, 0}, turned),        // 3: other closing axis
      Hand(0.6f, {0.05f, 0, 0}, I),         // 4: elsewhere
  };
  EXPECT_EQ(RankAndDeduplicate(c, 0.01f, 15.0f, 10), (std::vector<std::size_t>{1, 3, 4}));
  EXPECT_EQ(RankAndDeduplicate(c, 0.01f, 15.0f, 2), (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(RankAndDeduplicate(c, 0.0f, 15.0f, 10), (std::vector<std::size_t>{1, 2, 3, 4, 0}));
}

TEST(GraspRanking, TiesKeepGenerationOrder) {
  const Eigen::Matrix3f I = Eigen::Matrix3f::Identity();
  const std::vector<HandCandidate> c{Hand(0.5f, {0, 0, 0}, I), Hand(0.5f, {1, 0, 0}, I),
                                     Hand(0.5f, {2, 0, 0}, I)};
  EXPECT_EQ(RankAndDeduplicate(c, 0.01f, 15.0f, 10), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_TRUE(RankAndDeduplicate({}, 0.01f, 15.0f, 10).empty());
}

}  // namespace
}  // namespace graspd

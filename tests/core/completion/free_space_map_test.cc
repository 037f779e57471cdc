#include "core/completion/free_space_map.h"

#include <vector>

#include <gtest/gtest.h>

namespace graspd {
namespace {

// A wall at z = 1 m, 1 mm apart, seen from the origin.
std::vector<Eigen::Vector3f> Wall() {
  std::vector<Eigen::Vector3f> points;
  for (int i = -100; i <= 100; ++i) {
    for (int j = -100; j <= 100; ++j) points.emplace_back(0.001f * i, 0.001f * j, 1.0f);
  }
  return points;
}

TEST(FreeSpaceMapTest, InFrontOfTheSeenSurfaceIsFreeBehindItIsNot) {
  const FreeSpaceMap map(Wall(), Eigen::Vector3d::Zero());
  EXPECT_GT(map.bins(), 0u);
  EXPECT_TRUE(map.IsFree({0.02, 0.01, 0.5}, 0.01));
  EXPECT_FALSE(map.IsFree({0.04, 0.02, 1.5}, 0.01));
  // On the surface, within the tolerance: not free.
  EXPECT_FALSE(map.IsFree({0.0, 0.0, 0.995}, 0.01));
}

TEST(FreeSpaceMapTest, WhereNothingWasSeenIsUnknownNotFree) {
  const FreeSpaceMap map(Wall(), Eigen::Vector3d::Zero());
  EXPECT_FALSE(map.IsFree({0.5, 0.0, 0.5}, 0.01));  // outside the wall's rays
  const FreeSpaceMap empty({}, Eigen::Vector3d::Zero());
  EXPECT_FALSE(empty.IsFree({0.0, 0.0, 0.5}, 0.01));
}

TEST(FreeSpaceMapTest, TheSensorNeedNotBeAtTheOrigin) {
  std::vector<Eigen::Vector3f> wall = Wall();
  for (Eigen::Vector3f& p : wall) p += Eigen::Vector3f(1, 2, 3);
  const FreeSpaceMap map(wall, Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(map.IsFree({1.0, 2.0, 3.5}, 0.01));
  EXPECT_FALSE(map.IsFree({1.0, 2.0, 4.5}, 0.01));
}

}  // namespace
}  // namespace graspd

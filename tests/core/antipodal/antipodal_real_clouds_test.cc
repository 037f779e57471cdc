// The antipodal sampler on the GPD tutorial clouds: the krylon spray can
// (a complete model, no table) and the mug on a table. Every grasp is checked
// independently against the raw points: the closing region holds the surface,
// the fingers are clear of the scene and the table.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/antipodal/antipodal_grasp_sampler.h"
#include "tests/core/antipodal/grasp_checks.h"
#include "tests/core/antipodal/real_scenes.h"
#include "tests/support/real_clouds.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

// How far the sampler's 3 mm voxel centroids may sit from the raw points.
constexpr double kVoxelTolerance = 0.002;

void ExpectHeldAndClear(const AntipodalResult& result, const AntipodalRequest& request,
                        const std::optional<Plane>& table) {
  const Gripper& g = request.gripper;
  const std::vector<Eigen::Vector3f>& obstacles =
      request.scene ? request.scene->points : request.object->points;
  for (const Grasp& grasp : result.grasps) {
    EXPECT_EQ(grasp.planner, "antipodal");
    EXPECT_TRUE(testing::IsRotation(grasp.X_FG.linear()));
    EXPECT_GE(testing::PointsInClosingRegion(grasp, g, request.object->points), 10);
    EXPECT_NEAR(
        grasp.opening_m,
        testing::ExtentInClosingRegion(grasp, g, request.object->points) + g.opening_margin_m,
        2 * kVoxelTolerance);
    EXPECT_LE(grasp.opening_m, g.max_opening_m);
    EXPECT_EQ(testing::PointsInFingers(grasp, g, obstacles, kVoxelTolerance), 0);
    if (!table) continue;
    for (const auto& box : testing::FingerBoxes(grasp, g)) {
      EXPECT_GE(testing::LowestAbove(grasp, box, *table), 0.005 - 1e-6);
    }
    EXPECT_LE(grasp.X_FG.linear().col(2).dot(table->normal), 0.18) << "approach from below";
  }
}

void Print(const char* name, const AntipodalResult& r) {
  std::printf(
      "%s: %zu grasps of %zu candidates (collision %zu, support %zu, few %zu, wide %zu, "
      "not antipodal %zu)",
      name, r.grasps.size(), r.candidates, r.rejected_collision, r.rejected_support,
      r.rejected_too_few_points, r.rejected_too_wide, r.rejected_not_antipodal);
  for (const auto& t : r.timings) std::printf(" %s %.2f ms", t.stage.c_str(), t.ms);
  std::printf("\n");
}

TEST(AntipodalRealClouds, KrylonSprayCan) {
  const auto path = testing::DataPath("clouds/gpd/krylon.pcd");
  GRASPD_REQUIRE_DATA(path);
  const PointCloud can = testing::LoadDataCloud("clouds/gpd/krylon.pcd");
  ASSERT_GT(can.size(), 4000u);
  AntipodalRequest request;
  request.object = &can;
  // The model is centred on the origin: the sampler signs its normals
  // outwards from the centroid instead of towards this viewpoint.
  request.sensor_origin_F = Eigen::Vector3d::Zero();
  const auto result = SampleAntipodalGrasps(request, {});
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  Print("krylon", *result);
  ASSERT_GE(result->grasps.size(), 1u) << result->reason;
  EXPECT_GE(result->candidates, 100u);
  ExpectHeldAndClear(*result, request, std::nullopt);
  // The can is about 5.6 cm across: grasps close across it, plus the margin.
  for (const Grasp& g : result->grasps) EXPECT_LT(g.opening_m, 0.1);
}

TEST(AntipodalRealClouds, MugOnTable) {
  const auto path = testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  const PointCloud scene = testing::LoadDataCloud("clouds/gpd/table_mug.pcd");
  const auto mug = testing::SegmentTabletopObject(scene, Eigen::Vector3d::Zero());
  ASSERT_TRUE(mug.found);
  std::printf("mug: %zu points\n", mug.object.size());
  AntipodalRequest request;
  request.object = &mug.object;
  request.scene = &scene;
  request.support_plane_F = mug.table;
  request.object_id = 1;
  const auto result = SampleAntipodalGrasps(request, {});
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  Print("mug", *result);
  ASSERT_GE(result->grasps.size(), 1u) << result->reason;
  ExpectHeldAndClear(*result, request, mug.table);
  for (const Grasp& g : result->grasps) EXPECT_EQ(g.object_id, 1u);
}

}  // namespace
}  // namespace graspd

#include "core/pipelines/tabletop/tabletop_pipeline.h"

#include <gtest/gtest.h>

#include <atomic>

#include "tests/support/pcl_oracle.h"
#include "tests/support/real_clouds.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

struct MugScene {
  const char* path;
  std::optional<AxisAlignedBox> workspace;
};

// The stereo scene reaches 2.6 m into the room; like PCL's own tutorials on
// it, the table is the region nearer than 1.5 m.
std::vector<MugScene> MugScenes() {
  AxisAlignedBox near;
  near.max_m.z() = 1.5;
  return {{"clouds/pcl/table_scene_mug_stereo_textured.pcd", near},
          {"clouds/gpd/table_mug.pcd", std::nullopt}};
}

// The textbook PCL pipeline: voxel 5 mm, SAC plane 1 cm, drop the plane,
// Euclidean clusters 2 cm; the mug is the largest cluster above the plane.
struct Reference {
  Eigen::Vector3d normal;
  Eigen::Vector3d mug_centroid;
};
Reference PclReference(const PointCloud& cloud, const std::optional<AxisAlignedBox>& ws) {
  std::vector<Eigen::Vector3f> pts;
  for (const auto& p : cloud.points) {
    if (IsFinite(p) && (!ws || ws->Contains(p))) pts.push_back(p);
  }
  auto voxels = testing::PclVoxel(testing::ToPcl(pts), 0.005f);
  auto plane = testing::PclRansacPlane(voxels, 0.01);
  Reference ref;
  ref.normal = plane.normal;
  if (plane.d < 0) ref.normal = -ref.normal;  // towards the sensor at the origin
  const double d = plane.d < 0 ? -plane.d : plane.d;
  std::vector<Eigen::Vector3f> above;
  for (const auto& p : *voxels) {
    if (ref.normal.dot(p.getVector3fMap().cast<double>()) + d > 0.012) {
      above.push_back(p.getVector3fMap());
    }
  }
  auto above_pcl = testing::ToPcl(above);
  auto clusters = testing::PclClusters(above_pcl, 0.02, 40);
  EXPECT_FALSE(clusters.empty());
  ref.mug_centroid.setZero();
  if (clusters.empty()) return ref;
  for (int i : clusters[0].indices)
    ref.mug_centroid += (*above_pcl)[i].getVector3fMap().cast<double>();
  ref.mug_centroid /= static_cast<double>(clusters[0].indices.size());
  return ref;
}

TEST(TabletopPlannerTest, MugScenesAgreeWithPclAndFollowTheGraspRule) {
  const TabletopPlanner planner;
  for (const MugScene& scene : MugScenes()) {
    SCOPED_TRACE(scene.path);
    GRASPD_REQUIRE_DATA(testing::DataPath(scene.path));
    const PointCloud cloud = testing::LoadDataCloud(scene.path);
    TabletopRequest req;
    req.workspace = scene.workspace;
    auto result = planner.Plan(cloud, req);
    ASSERT_TRUE(result.ok()) << result.error().ToString();
    const Reference ref = PclReference(cloud, scene.workspace);

    ASSERT_TRUE(result->support_plane.has_value());
    EXPECT_LT(testing::AngleDeg(result->support_plane->normal, ref.normal), 3.0);
    ASSERT_EQ(result->objects.size(), 1u) << "the mug, and nothing else";
    const DetectedObject& mug = result->objects[0];
    EXPECT_LT((mug.centroid_F - ref.mug_centroid).norm(), 0.01);

    ASSERT_FALSE(result->grasps.empty()) << result->reason;
    const Grasp& g = result->grasps[0];
    EXPECT_EQ(g.object_id, mug.id);
    EXPECT_TRUE(g.X_FG.translation().isApprox(mug.centroid_F, 1e-9));
    const Eigen::Vector3d size = mug.collision_box.size_m;
    const bool flat = size.z() < size.x() && size.z() < size.y();
    EXPECT_EQ(g.approach, flat ? ApproachKind::kTop : ApproachKind::kSide);
    // Opening = the box's extent along the closing axis + margin.
    const Eigen::Vector3d closing = g.X_FG.linear().col(0);
    const Eigen::Matrix3d R = mug.collision_box.X_FB.linear();
    const double extent = std::abs(closing.dot(R.col(0))) * size.x() +
                          std::abs(closing.dot(R.col(1))) * size.y() +
                          std::abs(closing.dot(R.col(2))) * size.z();
    EXPECT_NEAR(g.opening_m, extent + req.gripper.opening_margin_m, 1e-6);
    EXPECT_LE(g.opening_m, req.gripper.max_opening_m);
    // A mug is 7-14 cm in each dimension, handle included.
    EXPECT_GT(size.minCoeff(), 0.05);
    EXPECT_LT(size.maxCoeff(), 0.16);
  }
}

TEST(TabletopPlannerTest, OrganizedCloudsGetImageBoxesAndImageGrasps) {
  const char* rel = "clouds/pcl/table_scene_mug_stereo_textured.pcd";
  GRASPD_REQUIRE_DATA(testing::DataPath(rel));
  const PointCloud cloud = testing::LoadDataCloud(rel);
  TabletopRequest req;
  req.workspace = MugScenes()[0].workspace;
  auto result = TabletopPlanner().Plan(cloud, req);
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result->objects.size(), 1u);
  ASSERT_TRUE(result->objects[0].image_box.has_value());
  const ImageBox box = *result->objects[0].image_box;
  ASSERT_FALSE(result->grasps.empty());
  ASSERT_TRUE(result->grasps[0].image_grasp.has_value());
  const ImageGrasp ig = *result->grasps[0].image_grasp;
  EXPECT_TRUE(box.Contains(static_cast<int>(ig.center_u_px), static_cast<int>(ig.center_v_px)));
  EXPECT_GT(ig.width_px, 20.0);

  // Aiming at a pixel box away from the mug yields no grasp, with a reason.
  req.target_image_box = ImageBox{0, 0, 10, 10};
  auto aimed = TabletopPlanner().Plan(cloud, req);
  ASSERT_TRUE(aimed.ok());
  EXPECT_TRUE(aimed->grasps.empty());
  EXPECT_FALSE(aimed->reason.empty());
}

TEST(TabletopPlannerTest, BadInputIsRejectedWithTheField) {
  const TabletopPlanner planner;
  PointCloud cloud = PointCloud::Unorganized({{0, 0, 1}, {0, 0.1f, 1}, {0.1f, 0, 1}});
  TabletopRequest req;
  req.gripper.max_opening_m = 0;
  EXPECT_EQ(planner.Plan(cloud, req).error().field, "gripper.max_opening_m");
  req = {};
  req.sensor_origin_F.x() = std::nan("");
  EXPECT_EQ(planner.Plan(cloud, req).error().field, "sensor_origin");
  req = {};
  req.gravity_F = Eigen::Vector3d::Zero();
  EXPECT_EQ(planner.Plan(cloud, req).error().field, "gravity");
  req = {};
  AxisAlignedBox inverted;
  inverted.min_m = Eigen::Vector3d::Ones();
  inverted.max_m = Eigen::Vector3d::Zero();
  req.workspace = inverted;
  EXPECT_EQ(planner.Plan(cloud, req).error().field, "workspace");
  cloud.width = 7;
  EXPECT_EQ(planner.Plan(cloud, {}).error().field, "cloud");
}

TEST(TabletopPlannerTest, EmptyOrPlanelessScenesAreOkWithAReason) {
  const TabletopPlanner planner;
  auto empty = planner.Plan(PointCloud{}, {});
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty->grasps.empty());
  EXPECT_EQ(empty->reason, "no finite points inside the workspace");
  const float nan = std::nanf("");
  auto all_nan = planner.Plan(PointCloud::Unorganized({{nan, nan, nan}}), {});
  ASSERT_TRUE(all_nan.ok());
  EXPECT_FALSE(all_nan->reason.empty());
}

TEST(TabletopPlannerTest, StopTokenStopsBetweenStages) {
  const char* rel = "clouds/gpd/table_mug.pcd";
  GRASPD_REQUIRE_DATA(testing::DataPath(rel));
  const PointCloud cloud = testing::LoadDataCloud(rel);
  std::atomic<int> polls{0};
  // Fires at the third check: crop and downsample ran, the plane did not.
  StopToken stop([&]() -> std::optional<ErrorCode> {
    return ++polls >= 3 ? std::optional(ErrorCode::kDeadlineExceeded) : std::nullopt;
  });
  auto r = TabletopPlanner().Plan(cloud, {}, stop);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kDeadlineExceeded);
  EXPECT_NE(r.error().message.find("plane"), std::string::npos);
  EXPECT_EQ(polls.load(), 3);
}

TEST(TabletopPlannerTest, ConfigValidationNamesTheMember) {
  TabletopPlannerConfig c;
  EXPECT_FALSE(ValidateTabletopConfig(c).has_value());
  c.cluster_tolerance_m = 0;
  EXPECT_EQ(ValidateTabletopConfig(c)->field, "cluster_tolerance_m");
  c = {};
  c.max_cluster_points = 1;
  EXPECT_EQ(ValidateTabletopConfig(c)->field, "max_cluster_points");
}

}  // namespace
}  // namespace graspd

#include "client/graspctl/plan_request.h"

#include <gtest/gtest.h>

#include "client/graspctl/bench.h"
#include "core/io/packed_cloud.h"
#include "tests/support/test_data.h"

namespace graspd::graspctl {
namespace {

TEST(PlanRequestTest, ExampleSendsTheSyntheticSceneAsPackedCloud) {
  PlanArgs args;
  args.scene.example = true;
  auto loaded = LoadPlan(args, false);
  ASSERT_TRUE(loaded.ok()) << loaded.error().ToString();
  const auto& cloud = loaded->request.cloud();
  EXPECT_EQ(cloud.width(), 640u);
  EXPECT_EQ(cloud.height(), 480u);
  EXPECT_EQ(cloud.point_step_bytes(), 16u);
  EXPECT_EQ(cloud.data().size(), 640u * 480u * 16u);
  EXPECT_EQ(cloud.frame_id(), "camera");
  ASSERT_TRUE(loaded->cloud);
  EXPECT_EQ(loaded->request.planner(), graspd::v1::PLANNER_AUTO);
  // The packed bytes decode back to the same points.
  PackedCloudView view;
  view.width = cloud.width();
  view.height = cloud.height();
  view.point_step_bytes = cloud.point_step_bytes();
  view.data = cloud.data();
  for (const auto& f : cloud.fields()) {
    view.fields.push_back(PackedField{f.name(), f.offset_bytes(),
                                      static_cast<PackedFieldType>(f.type() - 1), f.count()});
  }
  auto back = UnpackCloud(view);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(back->CountFinite(), loaded->cloud->CountFinite());
}

TEST(PlanRequestTest, OptionsLandInTheRequest) {
  PlanArgs args;
  args.scene.scene_name = "s1";
  args.planner = "auto";
  args.roi = std::array<double, 6>{-1, -2, 0.1, 1, 2, 3};
  args.gripper = {0.1, 0.05, 0.03};
  args.gravity = Eigen::Vector3d(0, 0.7, 0.7);
  args.max_grasps = 4;
  auto loaded = LoadPlan(args, true);
  ASSERT_TRUE(loaded.ok());
  const auto& r = loaded->request;
  EXPECT_EQ(r.scene_name(), "s1");
  EXPECT_FALSE(loaded->cloud);
  EXPECT_EQ(r.planner(), graspd::v1::PLANNER_AUTO);
  EXPECT_DOUBLE_EQ(r.workspace().min_m().y(), -2);
  EXPECT_DOUBLE_EQ(r.workspace().max_m().z(), 3);
  EXPECT_DOUBLE_EQ(r.gripper().max_opening_m(), 0.1);
  EXPECT_DOUBLE_EQ(r.gripper().finger_depth_m(), 0.05);
  EXPECT_DOUBLE_EQ(r.gripper().finger_width_m(), 0.03);
  EXPECT_DOUBLE_EQ(r.gripper().finger_thickness_m(), 0.0);  // server default
  EXPECT_DOUBLE_EQ(r.gravity().y(), 0.7);
  EXPECT_EQ(r.limits().max_grasps(), 4u);
}

TEST(PlanRequestTest, CloudFileSentAsBytesOrPacked) {
  const auto path = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  PlanArgs args;
  args.scene.cloud_path = path.string();
  auto bytes = LoadPlan(args, false);
  ASSERT_TRUE(bytes.ok()) << bytes.error().ToString();
  EXPECT_EQ(bytes->request.cloud_file().format(), graspd::v1::CLOUD_FILE_FORMAT_PCD);
  EXPECT_EQ(bytes->request.cloud_file().data(), graspd::testing::ReadFileBytes(path));
  EXPECT_FALSE(bytes->cloud);
  args.scene.packed = true;
  auto packed = LoadPlan(args, false);
  ASSERT_TRUE(packed.ok()) << packed.error().ToString();
  EXPECT_EQ(packed->request.cloud().width() * packed->request.cloud().height(), 104444u);
}

TEST(PlanRequestTest, MissingOrUnknownFilesNameThePath) {
  PlanArgs args;
  args.scene.cloud_path = "/nonexistent/cloud.pcd";
  auto missing = LoadPlan(args, false);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(missing.error().ToString().find("/nonexistent/cloud.pcd"), std::string::npos);
  args.scene.cloud_path = "cloud.xyz";
  EXPECT_FALSE(LoadPlan(args, false).ok());
}

TEST(BenchTest, NearestRankPercentiles) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  EXPECT_DOUBLE_EQ(Percentile(v, 50), 50);
  EXPECT_DOUBLE_EQ(Percentile(v, 90), 90);
  EXPECT_DOUBLE_EQ(Percentile(v, 99), 99);
  EXPECT_DOUBLE_EQ(Percentile(v, 100), 100);
  EXPECT_DOUBLE_EQ(Percentile(v, 0), 1);
  EXPECT_DOUBLE_EQ(Percentile({}, 50), 0);
  EXPECT_DOUBLE_EQ(Percentile({7}, 99), 7);
}

TEST(PlanRequestTest, RgbdFilesBecomeAnRgbdFrameWithTheTarget) {
  const auto dir = graspd::testing::DataPath("rgbd/open3d");
  GRASPD_REQUIRE_DATA(dir / "TUM_depth.png");
  PlanArgs args;
  args.scene.depth_path = (dir / "TUM_depth.png").string();
  args.scene.color_path = (dir / "TUM_color.png").string();
  args.scene.intrinsics_path = (dir / "camera_primesense.json").string();  // Open3D layout
  args.scene.depth_scale_m = 0.0002;
  args.target = "bottle";
  auto loaded = LoadPlan(args, true);
  ASSERT_TRUE(loaded.ok()) << loaded.error().ToString();
  const graspd::v1::RgbdFrame& f = loaded->request.rgbd();
  EXPECT_EQ(f.depth().encoding(), graspd::v1::IMAGE_ENCODING_PNG);  // 16-bit PNG sent as is
  EXPECT_DOUBLE_EQ(f.depth().depth_scale_m(), 0.0002);
  EXPECT_EQ(f.color().encoding(), graspd::v1::IMAGE_ENCODING_PNG);
  EXPECT_EQ(f.intrinsics().width_px(), 640u);
  EXPECT_DOUBLE_EQ(f.intrinsics().fx_px(), 525.0);
  EXPECT_DOUBLE_EQ(f.intrinsics().cy_px(), 239.5);
  EXPECT_EQ(loaded->request.target().class_name(), "bottle");
  EXPECT_EQ(loaded->request.planner(), graspd::v1::PLANNER_AUTO);
  ASSERT_TRUE(loaded->cloud);  // decoded locally for --png / --ply
  EXPECT_TRUE(loaded->cloud->organized());
  EXPECT_GT(loaded->cloud->CountFinite(), 100000u);

  args.scene.intrinsics_path = (dir / "TUM_color.png").string();  // not JSON
  auto bad = LoadPlan(args, false);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().ToString().find("intrinsics JSON"), std::string::npos);
}

}  // namespace
}  // namespace graspd::graspctl

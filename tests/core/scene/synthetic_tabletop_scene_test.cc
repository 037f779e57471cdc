#include "core/scene/synthetic_tabletop_scene.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace graspd {
namespace {

SyntheticTabletopScene MakeScene(const TabletopSceneConfig& config) {
  auto scene = SyntheticTabletopScene::Create(config);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().ToString());
  return std::move(scene).value();
}

TabletopSceneConfig ExactConfig() {
  TabletopSceneConfig c;
  c.noise_sigma_at_1m_m = 0.0;
  c.dropout_probability = 0.0;
  return c;
}

TEST(SyntheticTabletopSceneTest, OrganizedColouredCloudWithMisses) {
  const SyntheticTabletopScene scene = MakeScene({});
  const PointCloud& cloud = scene.cloud();
  EXPECT_EQ(cloud.width, 640u);
  EXPECT_EQ(cloud.height, 480u);
  EXPECT_TRUE(cloud.IsConsistent());
  EXPECT_TRUE(cloud.has_colors());
  EXPECT_EQ(cloud.frame_id, "camera");
  const std::size_t finite = cloud.CountFinite();
  EXPECT_GT(finite, 100000u);
  EXPECT_LT(finite, cloud.size());  // rays past the table edge miss
  for (const auto& p : cloud.points) {
    if (!IsFinite(p)) continue;
    EXPECT_GT(p.z(), 0.5f);
    EXPECT_LT(p.z(), 1.6f);
  }
}

TEST(SyntheticTabletopSceneTest, SameSeedSameCloudOtherSeedDiffers) {
  const SyntheticTabletopScene a = MakeScene({});
  const SyntheticTabletopScene b = MakeScene({});
  TabletopSceneConfig other;
  other.seed = 8;
  const SyntheticTabletopScene c = MakeScene(other);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.cloud().size(); ++i) {
    const Eigen::Vector3f& pa = a.cloud().points[i];
    const Eigen::Vector3f& pb = b.cloud().points[i];
    ASSERT_EQ(IsFinite(pa), IsFinite(pb));
    if (IsFinite(pa)) {
      ASSERT_EQ(pa, pb) << "pixel " << i;
    }
    if (IsFinite(pa) && IsFinite(c.cloud().points[i]) && pa != c.cloud().points[i]) ++differing;
  }
  EXPECT_EQ(a.cloud().colors, b.cloud().colors);
  EXPECT_GT(differing, 100000u);
}

TEST(SyntheticTabletopSceneTest, TablePointsLieOnTheTruthPlane) {
  const SyntheticTabletopScene scene = MakeScene(ExactConfig());
  const Plane& plane = scene.truth().table_C;
  EXPECT_NEAR(plane.normal.norm(), 1.0, 1e-12);
  EXPECT_GT(plane.d, 0.0);  // the camera (origin of C) is on the side the normal points to
  std::size_t table = 0;
  for (std::size_t i = 0; i < scene.cloud().size(); ++i) {
    if (scene.pixel_labels()[i] != -1) continue;
    ++table;
    EXPECT_NEAR(plane.SignedDistance(scene.cloud().points[i].cast<double>()), 0.0, 1e-5);
  }
  EXPECT_EQ(table, scene.truth().table_points);
  EXPECT_GT(table, 100000u);
}

TEST(SyntheticTabletopSceneTest, ObjectPointsLieInTheirTruthBoxesAboveThePlane) {
  const SyntheticTabletopScene scene = MakeScene(ExactConfig());
  const auto& truth = scene.truth();
  ASSERT_EQ(truth.objects.size(), scene.config().objects.size());
  std::vector<std::size_t> counts(truth.objects.size(), 0);
  for (std::size_t i = 0; i < scene.cloud().size(); ++i) {
    const int label = scene.pixel_labels()[i];
    if (label < 0) continue;
    ++counts[label];
    const auto& box = truth.objects[label].box_C;
    const Eigen::Vector3d p_B = box.X_FB.inverse() * scene.cloud().points[i].cast<double>();
    EXPECT_TRUE((p_B.array().abs() <= 0.5 * box.size_m.array() + 1e-5).all())
        << truth.objects[label].label << " p_B = " << p_B.transpose();
    EXPECT_GT(truth.table_C.SignedDistance(scene.cloud().points[i].cast<double>()), -1e-5);
  }
  for (std::size_t k = 0; k < counts.size(); ++k) {
    EXPECT_EQ(counts[k], truth.objects[k].visible_points);
    EXPECT_GT(counts[k], 300u) << truth.objects[k].label;
    // The box stands on the table: its centre is half its height above the plane.
    const auto& o = truth.objects[k];
    EXPECT_NEAR(truth.table_C.SignedDistance(o.centroid_C), 0.5 * o.box_C.size_m.z(), 1e-9);
  }
}

TEST(SyntheticTabletopSceneTest, CylinderPointsLieOnItsSurface) {
  TabletopSceneConfig config = ExactConfig();
  config.objects = {{"mug", ScenePrimitive::kCylinder, {0.0, 0.0}, 0.0, {0.08, 0.08, 0.1}, {}}};
  const SyntheticTabletopScene scene = MakeScene(config);
  const Pose X_WC = scene.truth().X_CW.inverse();
  std::size_t n = 0;
  for (std::size_t i = 0; i < scene.cloud().size(); ++i) {
    if (scene.pixel_labels()[i] != 0) continue;
    ++n;
    const Eigen::Vector3d p_W = X_WC * scene.cloud().points[i].cast<double>();
    const double radial = std::hypot(p_W.x(), p_W.y());
    const bool side = std::abs(radial - 0.04) < 1e-5;
    const bool cap = std::abs(p_W.z() - 0.1) < 1e-5 && radial < 0.04 + 1e-5;
    EXPECT_TRUE(side || cap) << p_W.transpose();
  }
  EXPECT_GT(n, 1000u);
}

TEST(SyntheticTabletopSceneTest, CameraLooksDownAtTheTableCentre) {
  const TabletopSceneConfig config;
  const Pose X_WC = SceneCameraPose(config);
  EXPECT_TRUE(X_WC.linear().isUnitary(1e-12));
  EXPECT_NEAR(X_WC.linear().determinant(), 1.0, 1e-12);
  EXPECT_NEAR(X_WC.translation().norm(), 1.0, 1e-12);
  EXPECT_NEAR(X_WC.translation().z(), std::sin(M_PI / 4), 1e-12);
  // The table centre projects to the principal point.
  const Eigen::Vector3d p_C = X_WC.inverse() * Eigen::Vector3d::Zero();
  EXPECT_NEAR(p_C.x(), 0.0, 1e-12);
  EXPECT_NEAR(p_C.y(), 0.0, 1e-12);
  EXPECT_NEAR(p_C.z(), 1.0, 1e-12);
}

TEST(SyntheticTabletopSceneTest, NoiseGrowsWithDistance) {
  TabletopSceneConfig noisy;
  noisy.dropout_probability = 0.0;
  noisy.noise_sigma_at_1m_m = 0.002;
  const SyntheticTabletopScene scene = MakeScene(noisy);
  const Plane& plane = scene.truth().table_C;
  double near_sq = 0, far_sq = 0;
  std::size_t near_n = 0, far_n = 0;
  for (std::size_t i = 0; i < scene.cloud().size(); ++i) {
    if (scene.pixel_labels()[i] != -1) continue;
    const Eigen::Vector3d p = scene.cloud().points[i].cast<double>();
    const double e = plane.SignedDistance(p);
    if (p.z() < 0.85) {
      near_sq += e * e;
      ++near_n;
    }
    if (p.z() > 1.15) {
      far_sq += e * e;
      ++far_n;
    }
  }
  ASSERT_GT(near_n, 1000u);
  ASSERT_GT(far_n, 1000u);
  EXPECT_GT(std::sqrt(far_sq / far_n), 1.4 * std::sqrt(near_sq / near_n));
}

TEST(SyntheticTabletopSceneTest, InvalidConfigNamesTheField) {
  TabletopSceneConfig c;
  c.objects[2].size_m.z() = -1;
  auto r = SyntheticTabletopScene::Create(c);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(r.error().field, "objects[2].size_m");
  TabletopSceneConfig d;
  d.fx_px = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(SyntheticTabletopScene::Create(d).error().field, "fx_px");
  TabletopSceneConfig e;
  e.objects[0].position_W = {5.0, 0.0};
  EXPECT_EQ(SyntheticTabletopScene::Create(e).error().field, "objects[0].position_W");
}

}  // namespace
}  // namespace graspd

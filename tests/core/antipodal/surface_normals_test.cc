// PCA normals and local frames of core/antipodal against analytic surfaces and
// against PCL's NormalEstimation (the oracle) on the krylon spray can.
#include "core/antipodal/surface_normals.h"

#include <gtest/gtest.h>
#include <pcl/features/normal_3d.h>

#include <algorithm>
#include <cmath>

#include "core/segmentation/voxel_downsampler.h"
#include "tests/core/antipodal/grasp_checks.h"
#include "tests/support/pcl_oracle.h"
#include "tests/support/real_clouds.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

TEST(SurfaceNormals, PlaneNormalsFaceTheViewpoint) {
  auto pts = testing::TablePatch(0.05f, 0.002f);
  testing::AddNoise(&pts, 0.0002f, 3);
  const PointKdTree tree(pts);
  const auto normals = EstimateSurfaceNormals(tree, pts, 0.01f, {{0.1f, 0.0f, 0.5f}, false});
  for (const auto& n : normals) {
    ASSERT_NEAR(n.norm(), 1.0f, 1e-4f);
    EXPECT_GT(n.z(), 0.98f);
  }
}

TEST(SurfaceNormals, SphereNormalsPointAwayFromTheCentre) {
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 120; ++j) {
      const float t = 3.14159265f * (i + 0.5f) / 60, p = 2 * 3.14159265f * j / 120;
      pts.emplace_back(0.05f * std::sin(t) * std::cos(p), 0.05f * std::sin(t) * std::sin(p),
                       0.05f * std::cos(t));
    }
  }
  const PointKdTree tree(pts);
  const auto normals = EstimateSurfaceNormals(tree, pts, 0.008f, {Eigen::Vector3f::Zero(), true});
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_GT(normals[i].dot(pts[i].normalized()), 0.99f) << i;
  }
}

TEST(SurfaceNormals, IsolatedOrCollinearPointsHaveNoNormal) {
  const std::vector<Eigen::Vector3f> pts{{0, 0, 0}, {0.01f, 0, 0}, {0.02f, 0, 0}, {1, 1, 1}};
  const PointKdTree tree(pts);
  for (const auto& n : EstimateSurfaceNormals(tree, pts, 0.05f, {})) {
    EXPECT_EQ(n, Eigen::Vector3f::Zero());
  }
}

TEST(SurfaceNormals, CylinderFrameFollowsTheAxis) {
  auto pts = testing::CylinderSurface(0.0f, 0.0f, 0.03f, 0.1f, 0.002f);
  const PointKdTree tree(pts);
  const auto normals = EstimateSurfaceNormals(tree, pts, 0.01f, {{0, 0, 0.05f}, true});
  int checked = 0;
  for (std::size_t i = 0; i < pts.size(); i += 37) {
    const Eigen::Vector3f& p = pts[i];
    if (p.z() < 0.02f || p.z() > 0.08f) continue;  // away from the cap and the open base
    const auto frame = EstimateLocalFrame(tree, normals, p, normals[i], 0.015f);
    ASSERT_TRUE(frame.has_value());
    const Eigen::Vector3f radial = Eigen::Vector3f(p.x(), p.y(), 0).normalized();
    EXPECT_GT(frame->normal.dot(radial), 0.99f);
    EXPECT_GT(std::abs(frame->curvature_axis.z()), 0.99f);
    EXPECT_NEAR(frame->binormal.dot(frame->normal.cross(frame->curvature_axis)), 1.0f, 1e-4f);
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST(SurfaceNormals, AgreesWithPclNormalEstimationOnKrylon) {
  const auto path = testing::DataPath("clouds/gpd/krylon.pcd");
  GRASPD_REQUIRE_DATA(path);
  const PointCloud can = testing::LoadDataCloud("clouds/gpd/krylon.pcd");
  SampledPoints finite;
  for (std::size_t i = 0; i < can.size(); ++i) {
    if (IsFinite(can.points[i])) finite.push_back(can.points[i], static_cast<std::uint32_t>(i));
  }
  const std::vector<Eigen::Vector3f> pts = VoxelDownsample(finite, 0.003f).points.points;
  const Eigen::Vector3f viewpoint(0.3f, -0.2f, 0.4f);
  const PointKdTree tree(pts);
  const auto ours = EstimateSurfaceNormals(tree, pts, 0.01f, {viewpoint, false});

  const auto cloud = testing::ToPcl(pts);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(cloud);
  estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  estimation.setRadiusSearch(0.01);
  estimation.setViewPoint(viewpoint.x(), viewpoint.y(), viewpoint.z());
  pcl::PointCloud<pcl::Normal> theirs;
  estimation.compute(theirs);
  ASSERT_EQ(theirs.size(), pts.size());

  std::vector<double> angles;
  int sign_agrees = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3f t = theirs[i].getNormalVector3fMap();
    if (!t.allFinite() || ours[i].squaredNorm() < 0.5f) continue;
    angles.push_back(testing::AngleDeg(ours[i].cast<double>(), t.cast<double>()));
    sign_agrees += ours[i].dot(t) > 0;
  }
  ASSERT_GT(angles.size(), pts.size() * 9 / 10);
  std::sort(angles.begin(), angles.end());
  EXPECT_LT(angles[angles.size() / 2], 0.5);
  EXPECT_LT(angles[angles.size() * 95 / 100], 3.0);
  EXPECT_GE(sign_agrees, static_cast<int>(angles.size()) * 99 / 100);
}

}  // namespace
}  // namespace graspd

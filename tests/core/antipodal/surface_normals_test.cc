// core/mesh's PCA normals and curvature, and core/antipodal's local frames,
// against analytic surfaces and against PCL's NormalEstimation (the oracle) on
// the GPD clouds: the krylon spray can (the sampler's use) and the table_mug
// scan at object segmentation's radius (its normals and curvature).
#include "core/mesh/surface_normals.h"

#include <gtest/gtest.h>
#include <pcl/features/normal_3d.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/antipodal/local_frame.h"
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
  const auto normals = EstimateSurfaceNormals(tree, pts, 0.01, {{0.1f, 0.0f, 0.5f}, false});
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
  const auto normals = EstimateSurfaceNormals(tree, pts, 0.008, {Eigen::Vector3f::Zero(), true});
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_GT(normals[i].dot(pts[i].normalized()), 0.99f) << i;
  }
}

TEST(SurfaceNormals, IsolatedOrCollinearPointsHaveNoNormal) {
  const std::vector<Eigen::Vector3f> pts{{0, 0, 0}, {0.01f, 0, 0}, {0.02f, 0, 0}, {1, 1, 1}};
  const PointKdTree tree(pts);
  for (const auto& n : EstimateSurfaceNormals(tree, pts, 0.05, {})) {
    EXPECT_EQ(n, Eigen::Vector3f::Zero());
  }
}

TEST(SurfaceNormals, CylinderFrameFollowsTheAxis) {
  auto pts = testing::CylinderSurface(0.0f, 0.0f, 0.03f, 0.1f, 0.002f);
  const PointKdTree tree(pts);
  const auto normals = EstimateSurfaceNormals(tree, pts, 0.01, {{0, 0, 0.05f}, true});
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

// PCL's radius search is strict (FLANN: squared distance < radius²): points
// exactly one radius apart are not neighbours, so none of these three has a
// normal, in PCL or here.
TEST(SurfaceNormals, TheRadiusIsStrictAsInPcl) {
  const std::vector<Eigen::Vector3f> pts{{0, 0, 0}, {0.01f, 0, 0}, {0, 0.01f, 0}};
  const PointKdTree tree(pts);
  const NormalsAndCurvature ours = EstimateNormalsAndCurvature(tree, pts, 0.01, {});
  const pcl::PointCloud<pcl::Normal> theirs = [&] {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
    estimation.setInputCloud(testing::ToPcl(pts));
    estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
    estimation.setRadiusSearch(0.01);
    pcl::PointCloud<pcl::Normal> out;
    estimation.compute(out);
    return out;
  }();
  ASSERT_EQ(theirs.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_FALSE(std::isfinite(theirs[i].normal_x)) << i;
    EXPECT_FALSE(HasNormal(ours.normals[i])) << i;
    EXPECT_TRUE(std::isnan(ours.curvature[i])) << i;
  }
  // A hair wider and the corner has both others (three points span a plane,
  // curvature 0); the ends, 1.41 cm apart, still have only two.
  const NormalsAndCurvature wider = EstimateNormalsAndCurvature(tree, pts, 0.0101, {});
  EXPECT_TRUE(HasNormal(wider.normals[0]));
  EXPECT_NEAR(wider.curvature[0], 0.0f, 1e-6f);
  EXPECT_FALSE(HasNormal(wider.normals[1]));
  EXPECT_FALSE(HasNormal(wider.normals[2]));
}

TEST(SurfaceNormals, CurvatureIsTheSurfaceVariation) {
  // A plane has none; on a sphere of radius R, evenly sampled, a
  // neighbourhood of radius r << R has about r² / (24 R²): over a disc of
  // radius r the depth ρ² / 2R has variance r⁴ / (48 R²), the in-plane
  // variances sum to r² / 2. Never more than 1/3.
  auto plane = testing::TablePatch(0.05f, 0.002f);
  const PointKdTree plane_tree(plane);
  for (const float c : EstimateNormalsAndCurvature(plane_tree, plane, 0.01, {}).curvature) {
    ASSERT_LT(c, 1e-6f);
  }
  std::vector<Eigen::Vector3f> sphere;
  for (int i = 0; i < 90; ++i) {
    for (int j = 0; j < 180; ++j) {
      const float t = 3.14159265f * (i + 0.5f) / 90, p = 2 * 3.14159265f * j / 180;
      sphere.emplace_back(0.05f * std::sin(t) * std::cos(p), 0.05f * std::sin(t) * std::sin(p),
                          0.05f * std::cos(t));
    }
  }
  const PointKdTree sphere_tree(sphere);
  const NormalsAndCurvature on_sphere =
      EstimateNormalsAndCurvature(sphere_tree, sphere, 0.01, {Eigen::Vector3f::Zero(), true});
  std::vector<float> c = on_sphere.curvature;
  std::sort(c.begin(), c.end());
  const float expected = 0.01f * 0.01f / (24 * 0.05f * 0.05f);
  EXPECT_NEAR(c[c.size() / 2], expected, 0.2f * expected);
  EXPECT_LE(c.back(), 1.0f / 3.0f);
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
  const auto ours = EstimateSurfaceNormals(tree, pts, 0.01, {viewpoint, false});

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

// Object segmentation's use: a single-view scan (the sensor at the origin),
// voxelised and searched as SegmentationConfig's defaults do (4 mm, 2 cm).
// The same points with a normal, the same signs, normals within a small
// angle, curvature within a small absolute difference.
TEST(SurfaceNormals, NormalsAndCurvatureAgreeWithPclOnTheTableMugScan) {
  const auto path = testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  const PointCloud scan = testing::LoadDataCloud("clouds/gpd/table_mug.pcd");
  SampledPoints finite;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (IsFinite(scan.points[i])) finite.push_back(scan.points[i], static_cast<std::uint32_t>(i));
  }
  const std::vector<Eigen::Vector3f> pts = VoxelDownsample(finite, 0.004f).points.points;
  ASSERT_GT(pts.size(), 5000u);
  const double radius_m = 0.02;
  const PointKdTree tree(pts);
  const NormalsAndCurvature ours =
      EstimateNormalsAndCurvature(tree, pts, radius_m, {Eigen::Vector3f::Zero(), false});

  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(testing::ToPcl(pts));
  estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  estimation.setRadiusSearch(radius_m);
  estimation.setViewPoint(0, 0, 0);
  pcl::PointCloud<pcl::Normal> theirs;
  estimation.compute(theirs);
  ASSERT_EQ(theirs.size(), pts.size());

  std::vector<double> angles, curvature_diffs;
  std::size_t presence_differs = 0, sign_agrees = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3f t = theirs[i].getNormalVector3fMap();
    const bool has_theirs = t.allFinite() && std::isfinite(theirs[i].curvature);
    if (has_theirs != HasNormal(ours.normals[i])) ++presence_differs;
    if (!has_theirs || !HasNormal(ours.normals[i])) continue;
    ASSERT_TRUE(std::isfinite(ours.curvature[i])) << i;
    const double cos = std::clamp<double>(std::abs(ours.normals[i].dot(t)), 0.0, 1.0);
    angles.push_back(std::acos(cos) * 180.0 / 3.14159265358979);
    sign_agrees += ours.normals[i].dot(t) > 0;
    curvature_diffs.push_back(std::abs(ours.curvature[i] - theirs[i].curvature));
  }
  // Same radius semantics, so the same points have a normal (a collinear
  // neighbourhood would differ; this scan has none).
  EXPECT_EQ(presence_differs, 0u) << "with a normal in one and not the other";
  ASSERT_GT(angles.size(), pts.size() * 9 / 10);
  EXPECT_EQ(sign_agrees, angles.size());
  std::sort(angles.begin(), angles.end());
  std::sort(curvature_diffs.begin(), curvature_diffs.end());
  // Measured: at most 0.03° and 4e-7 (float against double accumulation).
  EXPECT_LT(angles[angles.size() / 2], 0.01);
  EXPECT_LT(angles.back(), 0.2);
  EXPECT_LT(curvature_diffs[curvature_diffs.size() / 2], 1e-6);
  EXPECT_LT(curvature_diffs.back(), 1e-5);
}

}  // namespace
}  // namespace graspd

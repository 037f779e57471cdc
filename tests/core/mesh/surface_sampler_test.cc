#include <cmath>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "core/mesh/surface_sampler.h"
#include "tests/core/mesh/mesh_test_util.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

// Distance from p to triangle t's plane, and whether p's barycentric
// coordinates are all >= -eps (inside the triangle).
bool OnTriangle(const TriangleMesh& m, std::uint32_t t, const Eigen::Vector3f& p, double eps) {
  const auto& tri = m.triangles[t];
  const Eigen::Vector3d a = m.vertices[tri[0]].cast<double>();
  const Eigen::Vector3d b = m.vertices[tri[1]].cast<double>();
  const Eigen::Vector3d c = m.vertices[tri[2]].cast<double>();
  const Eigen::Vector3d q = p.cast<double>();
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area2 = n.norm();
  if (std::abs(n.normalized().dot(q - a)) > eps) return false;
  const double u = (c - b).cross(q - b).dot(n) / (area2 * area2);
  const double v = (a - c).cross(q - c).dot(n) / (area2 * area2);
  const double w = 1.0 - u - v;
  const double tol = eps / std::sqrt(area2);
  return u >= -tol && v >= -tol && w >= -tol;
}

TEST(SurfaceSamplerTest, AreaWeightedBetweenBigAndSmallTriangle) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {3, 0, 0}, {0, 3, 0}, {10, 0, 0}, {11, 0, 0}, {10, 1, 0}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}};  // areas 4.5 and 0.5 → 90 % / 10 %
  SurfaceSamplingOptions options;
  options.num_points = 20000;
  options.seed = 7;
  Result<SurfaceSamples> s = SampleSurface(m, options);
  ASSERT_TRUE(s.ok()) << s.error().ToString();
  ASSERT_EQ(s->points.size(), 20000u);
  std::size_t big = 0;
  for (std::uint32_t t : s->triangle) big += t == 0;
  EXPECT_NEAR(static_cast<double>(big) / 20000.0, 0.9, 0.01);  // ~4.7 sigma
  EXPECT_DOUBLE_EQ(s->surface_area_m2, 5.0);
}

TEST(SurfaceSamplerTest, UniformWithinATriangle) {
  // Half the area of the unit square's lower triangle lies below y = 1 - 1/sqrt(2).
  const TriangleMesh square = testing::UnitSquare();
  SurfaceSamplingOptions options;
  options.num_points = 20000;
  Result<SurfaceSamples> s = SampleSurface(square, options);
  ASSERT_TRUE(s.ok());
  std::size_t left = 0;
  for (const auto& p : s->points) left += p.x() < 0.5f;
  EXPECT_NEAR(static_cast<double>(left) / 20000.0, 0.5, 0.015);
}

TEST(SurfaceSamplerTest, PointsLieOnTheirTrianglesWithFaceNormals) {
  const TriangleMesh cube = testing::UnitCube();
  SurfaceSamplingOptions options;
  options.num_points = 2000;
  options.seed = 3;
  Result<SurfaceSamples> s = SampleSurface(cube, options);
  ASSERT_TRUE(s.ok());
  for (std::size_t i = 0; i < s->points.size(); ++i) {
    ASSERT_TRUE(OnTriangle(cube, s->triangle[i], s->points[i], 1e-6)) << i;
    EXPECT_NEAR(s->normals[i].norm(), 1.0f, 1e-5f);
    // Outward cube normals point away from the centre.
    EXPECT_GT(s->normals[i].dot(s->points[i] - Eigen::Vector3f::Constant(0.5f)), 0.0f);
  }
}

TEST(SurfaceSamplerTest, DeterministicForASeedAndDifferentAcrossSeeds) {
  const TriangleMesh cube = testing::UnitCube();
  SurfaceSamplingOptions options;
  options.num_points = 500;
  options.seed = 42;
  Result<SurfaceSamples> a = SampleSurface(cube, options);
  Result<SurfaceSamples> b = SampleSurface(cube, options);
  options.seed = 43;
  Result<SurfaceSamples> c = SampleSurface(cube, options);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a->points, b->points);
  EXPECT_EQ(a->triangle, b->triangle);
  EXPECT_NE(a->points, c->points);
}

TEST(SurfaceSamplerTest, DensityGivesCountFromArea) {
  SurfaceSamplingOptions options;
  options.points_per_m2 = 100.0;
  Result<SurfaceSamples> s = SampleSurface(testing::UnitCube(), options);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->points.size(), 600u);
}

TEST(SurfaceSamplerTest, RejectsEmptyDegenerateAndBadDensity) {
  SurfaceSamplingOptions options;
  EXPECT_EQ(SampleSurface(TriangleMesh{}, options).error().field, "sampling.mesh");
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}};
  EXPECT_EQ(SampleSurface(flat, options).error().field, "sampling.mesh");
  TriangleMesh bad_index = testing::UnitSquare();
  bad_index.triangles[1][2] = 9;
  EXPECT_EQ(SampleSurface(bad_index, options).error().field, "sampling.mesh");
  options.points_per_m2 = -1.0;
  EXPECT_EQ(SampleSurface(testing::UnitCube(), options).error().field, "sampling.points_per_m2");
  options.points_per_m2 = 1e12;
  EXPECT_EQ(SampleSurface(testing::UnitCube(), options).error().field, "sampling.num_points");
}

TEST(SurfaceSamplerTest, RealAirplaneWheelSamplesLieOnTheMesh) {
  const auto path = testing::DataPath("meshes/airplane_assembly/mini_fixedwing_02/wheel_left.stl");
  GRASPD_REQUIRE_DATA(path);
  Result<TriangleMesh> mesh = ReadMesh(testing::ReadFileBytes(path), MeshFormat::kStl, "mesh");
  ASSERT_TRUE(mesh.ok());
  SurfaceSamplingOptions options;
  options.num_points = 10000;
  Result<SurfaceSamples> s = SampleSurface(*mesh, options);
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s->surface_area_m2, SurfaceArea(*mesh), 1e-12);
  for (std::size_t i = 0; i < s->points.size(); ++i) {
    ASSERT_TRUE(OnTriangle(*mesh, s->triangle[i], s->points[i], 1e-6)) << i;
  }
}

}  // namespace
}  // namespace graspd

#include <random>

#include <gtest/gtest.h>

#include "core/demonstration/part_contact.h"
#include "core/mesh/surface_sampler.h"
#include "tests/core/demonstration/demonstration_test_util.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

std::vector<Eigen::Vector3f> RandomBlob(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.0f, 0.02f);
  std::vector<Eigen::Vector3f> points(n);
  for (auto& p : points) p = {g(rng), g(rng), g(rng)};
  return points;
}

void BruteForce(const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b,
                const Pose& X_AB, float radius, std::vector<std::uint8_t>& near_a,
                std::vector<std::uint8_t>& near_b) {
  near_a.assign(a.size(), 0);
  near_b.assign(b.size(), 0);
  for (std::size_t j = 0; j < b.size(); ++j) {
    const Eigen::Vector3f p_A = (X_AB * b[j].cast<double>()).cast<float>();
    for (std::size_t i = 0; i < a.size(); ++i) {
      if ((a[i] - p_A).squaredNorm() <= radius * radius) near_a[i] = near_b[j] = 1;
    }
  }
}

TEST(PartContactTest, EqualsBruteForceOnRandomBlobs) {
  const auto a = RandomBlob(1500, 1);
  const auto b = RandomBlob(1200, 2);
  const PointKdTree tree_a(a), tree_b(b);
  for (int k = 0; k < 6; ++k) {
    const Pose X_AB = testing::SkewPose(0.7 * k, Eigen::Vector3d(0.012 * k, -0.004 * k, 0.01));
    for (float radius : {0.001f, 0.004f}) {
      std::vector<std::uint8_t> fast_a, fast_b, slow_a, slow_b;
      FindContacts(tree_a, tree_b, X_AB, radius, fast_a, fast_b);
      BruteForce(a, b, X_AB, radius, slow_a, slow_b);
      // Float round-off of the two transform orders may flip a point sitting
      // exactly on the radius; random blobs make that vanishingly rare.
      EXPECT_EQ(fast_a, slow_a) << "k=" << k << " r=" << radius;
      EXPECT_EQ(fast_b, slow_b) << "k=" << k << " r=" << radius;
    }
  }
}

TEST(PartContactTest, TouchingCubesMarkOnlyTheTouchingFaces) {
  const float side = 0.02f;
  const auto cube = testing::CubeSurfaceGrid(side, 20);  // 1 mm grid
  const PointKdTree tree(cube);
  // B sits against A's +x face, shifted 0.2 mm sideways.
  Pose X_AB = Pose::Identity();
  X_AB.translation() = Eigen::Vector3d(side, 0.0002, 0.0);
  std::vector<std::uint8_t> near_a, near_b;
  FindContacts(tree, tree, X_AB, 0.0005f, near_a, near_b);
  std::size_t on_a = 0, on_b = 0;
  for (std::size_t i = 0; i < cube.size(); ++i) {
    const bool a_face = std::abs(cube[i].x() - side) < 1e-6f;
    const bool b_face = std::abs(cube[i].x()) < 1e-6f;
    // Face neighbours are 0.2 mm apart; the next points in from a face are 1 mm away.
    EXPECT_EQ(near_a[i] != 0, a_face) << cube[i].transpose();
    EXPECT_EQ(near_b[i] != 0, b_face) << cube[i].transpose();
    on_a += near_a[i];
    on_b += near_b[i];
  }
  EXPECT_EQ(on_a, 21u * 21u);
  EXPECT_EQ(on_b, 21u * 21u);
}

TEST(PartContactTest, FarApartFindsNothing) {
  const auto a = RandomBlob(500, 3);
  const PointKdTree tree(a);
  Pose X_AB = Pose::Identity();
  X_AB.translation() = Eigen::Vector3d(1.0, 0, 0);
  std::vector<std::uint8_t> near_a, near_b;
  FindContacts(tree, tree, X_AB, 0.005f, near_a, near_b);
  EXPECT_EQ(std::count(near_a.begin(), near_a.end(), 1), 0);
  EXPECT_EQ(std::count(near_b.begin(), near_b.end(), 1), 0);
}

// The airplane's wheel against the fuselage in the assembled pose (the STLs
// share the model frame) and slid 2 mm along x, as the benchmark does.
TEST(PartContactTest, AirplaneWheelOnFuselageEqualsBruteForce) {
  const auto dir = testing::DataPath("meshes/airplane_assembly/mini_fixedwing_02");
  GRASPD_REQUIRE_DATA(dir);
  std::vector<Eigen::Vector3f> clouds[2];
  const char* names[2] = {"fuselage.stl", "wheel_left.stl"};
  for (int k = 0; k < 2; ++k) {
    Result<TriangleMesh> mesh =
        ReadMesh(testing::ReadFileBytes(dir / names[k]), MeshFormat::kStl, names[k]);
    ASSERT_TRUE(mesh.ok()) << mesh.error().ToString();
    SurfaceSamplingOptions options;
    options.num_points = 3000;
    options.seed = 5;
    Result<SurfaceSamples> samples = SampleSurface(*mesh, options);
    ASSERT_TRUE(samples.ok());
    clouds[k] = samples->points;
  }
  const PointKdTree fuselage(clouds[0]), wheel(clouds[1]);
  for (double slide : {0.0, 0.002}) {
    Pose X_FW = Pose::Identity();
    X_FW.translation().x() = slide;
    std::vector<std::uint8_t> fast_f, fast_w, slow_f, slow_w;
    FindContacts(fuselage, wheel, X_FW, 0.005f, fast_f, fast_w);
    BruteForce(clouds[0], clouds[1], X_FW, 0.005f, slow_f, slow_w);
    EXPECT_EQ(fast_f, slow_f);
    EXPECT_EQ(fast_w, slow_w);
    EXPECT_GT(std::count(fast_w.begin(), fast_w.end(), 1), 0) << "the wheel touches its strut";
  }
}

}  // namespace
}  // namespace graspd

#include "sim/render/depth_renderer.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <utility>

#include <gtest/gtest.h>

namespace graspd::sim {
namespace {

// ---- Hand-built fixtures (metres, body frame B). ----

// A square of half-size `half_m` in the plane z_B = 0, normal +z_B.
RenderMesh Plane(float half_m) {
  RenderMesh m;
  m.mesh.vertices = {
      {-half_m, -half_m, 0}, {half_m, -half_m, 0}, {half_m, half_m, 0}, {-half_m, half_m, 0}};
  m.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// An axis-aligned box [lo, hi] in B.
RenderMesh Box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  RenderMesh m;
  for (int i = 0; i < 8; ++i) {
    m.mesh.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                                 i & 4 ? hi.z() : lo.z());
  }
  m.mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                      {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// An icosahedron subdivided `levels` times, vertices on the sphere of `radius_m` about the origin.
RenderMesh Icosphere(float radius_m, int levels) {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  std::vector<Eigen::Vector3f> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::uint32_t, 3>> f = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (Eigen::Vector3f& p : v) p.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoint;
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      auto [it, inserted] = midpoint.try_emplace(key, static_cast<std::uint32_t>(v.size()));
      if (inserted) v.push_back((v[a] + v[b]).normalized());
      return it->second;
    };
    std::vector<std::array<std::uint32_t, 3>> finer;
    for (const auto& tri : f) {
      const std::uint32_t ab = mid(tri[0], tri[1]), bc = mid(tri[1], tri[2]),
                          ca = mid(tri[2], tri[0]);
      finer.push_back({tri[0], ab, ca});
      finer.push_back({tri[1], bc, ab});
      finer.push_back({tri[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    f = std::move(finer);
  }
  RenderMesh m;
  for (const Eigen::Vector3f& p : v) m.mesh.vertices.push_back(radius_m * p);
  m.mesh.triangles = std::move(f);
  return m;
}

SensorNoiseModel Ideal() {
  SensorNoiseModel m;
  m.ideal = true;
  return m;
}

// Ray direction in W through pixel (col, row), scaled so that its z_C component is 1.
Eigen::Vector3d PixelRay_W(const PinholeCamera& cam, const Eigen::Isometry3d& X_WC, int col,
                           int row) {
  return X_WC.linear() *
         Eigen::Vector3d((col - cam.cx_px) / cam.fx_px, (row - cam.cy_px) / cam.fy_px, 1.0);
}

// Pixel (col, row) where p_W projects.
Eigen::Vector2i Project(const PinholeCamera& cam, const Eigen::Isometry3d& X_WC,
                        const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
  return {static_cast<int>(std::lround(cam.fx_px * p_C.x() / p_C.z() + cam.cx_px)),
          static_cast<int>(std::lround(cam.fy_px * p_C.y() / p_C.z() + cam.cy_px))};
}

std::size_t Index(const RenderedFrame& f, const Eigen::Vector2i& px) {
  return std::size_t(px.y()) * f.width_px + px.x();
}

// ---- Tests. ----

TEST(LookAt, BuildsAnOpenCvCameraFrame) {
  const Eigen::Isometry3d X_WC = LookAt({0, 0, 1}, {0, 0, 0}, Eigen::Vector3d::UnitY());
  EXPECT_TRUE(X_WC.linear().col(2).isApprox(-Eigen::Vector3d::UnitZ()));  // looks down
  EXPECT_TRUE(X_WC.linear().col(1).isApprox(-Eigen::Vector3d::UnitY()));  // image up = +y_W
  EXPECT_TRUE(X_WC.linear().col(0).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(X_WC.linear().determinant(), 1.0, 1e-12);
  EXPECT_TRUE(X_WC.translation().isApprox(Eigen::Vector3d(0, 0, 1)));
}

TEST(DepthRenderer, IdealPlaneMatchesAnalyticDepthEveryPixel) {
  DepthRenderer renderer;
  renderer.AddBody(Plane(5.0f));
  const PinholeCamera cam;
  const double tilt = 30.0 * M_PI / 180.0;
  const Eigen::Vector3d eye_W(0.1, -0.7 * std::sin(tilt), 0.7 * std::cos(tilt));
  const Eigen::Isometry3d X_WC = LookAt(eye_W, {0.1, 0, 0});
  const RenderedFrame frame = renderer.Render(cam, X_WC, Ideal(), 1);
  ASSERT_EQ(frame.depth_m.size(), std::size_t(cam.width_px) * cam.height_px);
  int compared = 0;
  for (int row = 0; row < cam.height_px; ++row) {
    for (int col = 0; col < cam.width_px; ++col) {
      const Eigen::Vector3d d_W = PixelRay_W(cam, X_WC, col, row);
      ASSERT_LT(d_W.z(), 0.0);  // every ray goes down to the plane
      const double z_m = -eye_W.z() / d_W.z();
      const std::size_t i = std::size_t(row) * cam.width_px + col;
      ASSERT_NEAR(frame.depth_m[i], z_m, 1e-4) << col << "," << row;
      ASSERT_EQ(frame.body_id[i], 0);
      ++compared;
    }
  }
  EXPECT_EQ(compared, cam.width_px * cam.height_px);
}

TEST(DepthRenderer, IdealSphereMatchesAnalyticDepthAndSilhouette) {
  const double radius_m = 0.05;
  DepthRenderer renderer;
  const int sphere = renderer.AddBody(Icosphere(static_cast<float>(radius_m), 5));
  const Eigen::Vector3d c_W(0.2, -0.1, 0.3);
  renderer.SetPose(sphere, Eigen::Isometry3d(Eigen::Translation3d(c_W)));
  const PinholeCamera cam;
  const Eigen::Vector3d eye_W = c_W + 0.6 * Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Eigen::Isometry3d X_WC = LookAt(eye_W, c_W);
  const RenderedFrame frame = renderer.Render(cam, X_WC, Ideal(), 1);
  const double edge_band_m = 0.6 / cam.fx_px;  // one pixel at the sphere's distance
  int interior = 0, silhouette_mismatch_near_edge = 0;
  for (int row = 0; row < cam.height_px; ++row) {
    for (int col = 0; col < cam.width_px; ++col) {
      const std::size_t i = std::size_t(row) * cam.width_px + col;
      const Eigen::Vector3d d_W = PixelRay_W(cam, X_WC, col, row);
      // |eye + t d - c|^2 = r^2, nearest root.
      const Eigen::Vector3d oc = eye_W - c_W;
      const double a = d_W.squaredNorm(), b = oc.dot(d_W),
                   c = oc.squaredNorm() - radius_m * radius_m;
      const double disc = b * b - a * c;
      const double miss_distance_m = (oc - (oc.dot(d_W) / a) * d_W).norm();  // ray to centre
      const bool analytic_hit = disc >= 0.0;
      const bool rendered_hit = !std::isnan(frame.depth_m[i]);
      if (std::abs(miss_distance_m - radius_m) < edge_band_m) {
        silhouette_mismatch_near_edge += analytic_hit != rendered_hit;
        continue;
      }
      ASSERT_EQ(rendered_hit, analytic_hit) << col << "," << row;
      ASSERT_EQ(frame.body_id[i], analytic_hit ? sphere : -1);
      if (!analytic_hit || miss_distance_m > radius_m - 2.0 * edge_band_m) continue;
      const double z_m = (-b - std::sqrt(disc)) / a;
      ASSERT_NEAR(frame.depth_m[i], z_m, 1e-4) << col << "," << row;
      ++interior;
    }
  }
  // The sphere is ~45 px in radius: thousands of interior pixels.
  EXPECT_GT(interior, 5000);
  EXPECT_LT(silhouette_mismatch_near_edge, 200);
}

struct TwoBoxes {
  DepthRenderer renderer;
  int table = renderer.AddBody(Plane(1.0f));
  int box_a = renderer.AddBody(Box({-0.15f, -0.03f, 0.0f}, {-0.09f, 0.03f, 0.1f}));
  int box_b = renderer.AddBody(Box({0.09f, -0.03f, 0.0f}, {0.15f, 0.03f, 0.05f}));
  PinholeCamera cam;
  Eigen::Isometry3d X_WC = LookAt({0, 0, 0.8}, {0, 0, 0}, Eigen::Vector3d::UnitY());
};

TEST(DepthRenderer, BodyIdPerPixel) {
  TwoBoxes s;
  const RenderedFrame f = s.renderer.Render(s.cam, s.X_WC, Ideal(), 1);
  const std::size_t on_a = Index(f, Project(s.cam, s.X_WC, {-0.12, 0, 0.1}));
  const std::size_t on_b = Index(f, Project(s.cam, s.X_WC, {0.12, 0, 0.05}));
  const std::size_t on_table = Index(f, Project(s.cam, s.X_WC, {0, 0.1, 0}));
  EXPECT_EQ(f.body_id[on_a], s.box_a);
  EXPECT_EQ(f.body_id[on_b], s.box_b);
  EXPECT_EQ(f.body_id[on_table], s.table);
  EXPECT_NEAR(f.depth_m[on_a], 0.7, 1e-4);
  EXPECT_NEAR(f.depth_m[on_b], 0.75, 1e-4);
  EXPECT_NEAR(f.depth_m[on_table], 0.8, 1e-4);
  // Beyond the 2 m table: background.
  DepthRenderer empty;
  const RenderedFrame none = empty.Render(s.cam, s.X_WC, Ideal(), 1);
  EXPECT_EQ(none.body_id[on_a], -1);
  EXPECT_TRUE(std::isnan(none.depth_m[on_a]));
  EXPECT_EQ(none.rgb[3 * on_a], kBackgroundGrey);
  std::map<int, int> count;
  for (const std::int32_t id : f.body_id) ++count[id];
  EXPECT_EQ(count.count(-1), 0u);  // the table fills the view
  EXPECT_GT(count[s.box_a], count[s.box_b] / 2);
}

TEST(DepthRenderer, SetVisibleHidesAndShowsAgain) {
  TwoBoxes s;
  const std::size_t on_a = Index(RenderedFrame{s.cam.width_px, s.cam.height_px, {}, {}, {}},
                                 Project(s.cam, s.X_WC, {-0.12, 0, 0.1}));
  s.renderer.SetVisible(s.box_a, false);
  RenderedFrame f = s.renderer.Render(s.cam, s.X_WC, Ideal(), 1);
  EXPECT_EQ(f.body_id[on_a], s.table);
  EXPECT_NEAR(f.depth_m[on_a], 0.8, 1e-4);
  for (const std::int32_t id : f.body_id) ASSERT_NE(id, s.box_a);
  s.renderer.SetVisible(s.box_a, true);
  f = s.renderer.Render(s.cam, s.X_WC, Ideal(), 1);
  EXPECT_EQ(f.body_id[on_a], s.box_a);
}

TEST(DepthRenderer, SetPoseMovesTheBody) {
  TwoBoxes s;
  // Near the box top's outer edge, so that the ray still meets the top once it is raised.
  const Eigen::Vector2i px = Project(s.cam, s.X_WC, {-0.135, 0, 0.1});
  const std::size_t on_a = std::size_t(px.y()) * s.cam.width_px + px.x();
  const RenderedFrame before = s.renderer.Render(s.cam, s.X_WC, Ideal(), 1);
  ASSERT_EQ(before.body_id[on_a], s.box_a);
  // Up by 0.1 m: 0.1 m nearer to the camera above.
  s.renderer.SetPose(s.box_a, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.1)));
  const RenderedFrame raised = s.renderer.Render(s.cam, s.X_WC, Ideal(), 1);
  EXPECT_EQ(raised.body_id[on_a], s.box_a);
  EXPECT_NEAR(raised.depth_m[on_a], before.depth_m[on_a] - 0.1, 1e-4);
  // Sideways by 0.3 m: the box leaves the pixel, and shows up where it went.
  s.renderer.SetPose(s.box_a, Eigen::Isometry3d(Eigen::Translation3d(0, 0.3, 0)));
  const RenderedFrame moved = s.renderer.Render(s.cam, s.X_WC, Ideal(), 1);
  EXPECT_EQ(moved.body_id[on_a], s.table);
  EXPECT_EQ(moved.body_id[Index(moved, Project(s.cam, s.X_WC, {-0.12, 0.3, 0.1}))], s.box_a);
  // A rotation about z_W by 90 degrees about the origin takes the box to -y.
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.renderer.SetPose(s.box_a, X_WB);
  const RenderedFrame rotated = s.renderer.Render(s.cam, s.X_WC, Ideal(), 1);
  EXPECT_EQ(rotated.body_id[Index(rotated, Project(s.cam, s.X_WC, {0, -0.12, 0.1}))], s.box_a);
}

TEST(DepthRenderer, EmptyMeshIsAllowedAndRendersNothing) {
  DepthRenderer renderer;
  EXPECT_EQ(renderer.AddBody(RenderMesh{}), 0);
  EXPECT_EQ(renderer.AddBody(Plane(1.0f)), 1);
  EXPECT_EQ(renderer.body_count(), 2);
  renderer.SetPose(0, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.1)));
  renderer.SetVisible(0, false);
  const RenderedFrame f =
      renderer.Render({}, LookAt({0, 0, 1}, {0, 0, 0}, Eigen::Vector3d::UnitY()), Ideal(), 1);
  for (const std::int32_t id : f.body_id) ASSERT_EQ(id, 1);
}

TEST(DepthRenderer, TextureSampledAtInterpolatedUv) {
  // A fronto-parallel quad textured with a 2x2 image: red top-left, green top-right, blue
  // bottom-left, white bottom-right (rows top down; OBJ v up).
  RenderMesh quad = Plane(0.1f);
  quad.corner_uv = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
  auto texture = std::make_shared<Texture>();
  texture->width_px = 2;
  texture->height_px = 2;
  texture->rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  quad.texture = texture;
  DepthRenderer renderer;
  renderer.AddBody(quad);
  const PinholeCamera cam;
  const Eigen::Isometry3d X_WC = LookAt({0, 0, 0.5}, {0, 0, 0}, Eigen::Vector3d::UnitY());
  const RenderedFrame f = renderer.Render(cam, X_WC, Ideal(), 1);
  // Lambert shading darkens off-axis pixels by a few levels.
  auto rgb_at = [&](double x, double y) {
    const std::size_t i = Index(f, Project(cam, X_WC, {x, y, 0}));
    return Eigen::Vector3i(f.rgb[3 * i] / 8, f.rgb[3 * i + 1] / 8, f.rgb[3 * i + 2] / 8);
  };
  // Plane vertex (-h,-h) has uv (0,0): bottom-left of the texture is at y_W < 0.
  EXPECT_EQ(rgb_at(-0.05, 0.05), Eigen::Vector3i(31, 0, 0));  // top-left: red
  EXPECT_EQ(rgb_at(0.05, 0.05), Eigen::Vector3i(0, 31, 0));
  EXPECT_EQ(rgb_at(-0.05, -0.05), Eigen::Vector3i(0, 0, 31));
  EXPECT_EQ(rgb_at(0.05, -0.05), Eigen::Vector3i(31, 31, 31));
  // Flat colour without texture.
  DepthRenderer flat;
  RenderMesh plane = Plane(0.1f);
  plane.flat_rgb = {1.0f, 0.5f, 0.0f};
  flat.AddBody(plane);
  const RenderedFrame g = flat.Render(cam, X_WC, Ideal(), 1);
  const std::size_t centre = Index(g, Project(cam, X_WC, {0, 0, 0}));
  EXPECT_EQ(g.rgb[3 * centre], 255);
  EXPECT_NEAR(g.rgb[3 * centre + 1], 128, 1);
  EXPECT_EQ(g.rgb[3 * centre + 2], 0);
}

// Depth statistics over a fronto-parallel plane at `distance_m` with the default noise model.
void ExpectNoiseStatistics(double distance_m) {
  DepthRenderer renderer;
  renderer.AddBody(Plane(5.0f));
  const PinholeCamera cam;
  // Camera at height distance_m, looking straight down: every pixel's depth is distance_m.
  const Eigen::Isometry3d X_WC = LookAt({0, 0, distance_m}, {0, 0, 0}, Eigen::Vector3d::UnitY());
  const SensorNoiseModel noise;
  const RenderedFrame f = renderer.Render(cam, X_WC, noise, 42, 2);
  double sum = 0.0, sum_sq = 0.0;
  int n = 0;
  for (const float z : f.depth_m) {
    if (std::isnan(z)) continue;
    sum += z;
    sum_sq += double(z) * z;
    ++n;
  }
  ASSERT_EQ(n, cam.width_px * cam.height_px);  // no dropouts on a plain plane in range
  const double mean = sum / n;
  const double std_m = std::sqrt(sum_sq / n - mean * mean);
  const double step_m =
      distance_m * distance_m * noise.disparity_step_px / (cam.fx_px * noise.baseline_m);
  const double sigma = AxialSigma(noise, distance_m);
  const double expected_std_m = std::sqrt(sigma * sigma + step_m * step_m / 12.0);
  EXPECT_NEAR(mean, distance_m, 0.0005) << distance_m;
  EXPECT_NEAR(std_m, expected_std_m, 0.15 * expected_std_m) << distance_m;
}

TEST(DepthRenderer, AxialNoiseStatisticsAt0_6m) { ExpectNoiseStatistics(0.6); }
TEST(DepthRenderer, AxialNoiseStatisticsAt1_0m) { ExpectNoiseStatistics(1.0); }

// A small camera (40x30 px, ~4 degrees field of view) whose central ray meets the plane z_W = 0
// at `incidence_deg` from the normal, 1 m away.
RenderedFrame RenderPlaneAtIncidence(double incidence_deg, const SensorNoiseModel& noise) {
  DepthRenderer renderer;
  renderer.AddBody(Plane(10.0f));
  PinholeCamera cam;
  cam.width_px = 40;
  cam.height_px = 30;
  cam.cx_px = 20;
  cam.cy_px = 15;
  const double a = incidence_deg * M_PI / 180.0;
  const Eigen::Vector3d eye_W(0, 0, std::cos(a));
  const Eigen::Vector3d view_W(std::sin(a), 0, -std::cos(a));
  return renderer.Render(cam, LookAt(eye_W, eye_W + view_W, Eigen::Vector3d::UnitY()), noise, 5, 1);
}

int Returns(const RenderedFrame& f) {
  int n = 0;
  for (const float z : f.depth_m) n += !std::isnan(z);
  return n;
}

TEST(DepthRenderer, GrazingPlaneReturnsNothingWithTheSensorModel) {
  SensorNoiseModel noise;
  noise.projector_shadow = false;  // only the incidence test may drop
  EXPECT_EQ(Returns(RenderPlaneAtIncidence(85.0, noise)), 0);
  EXPECT_EQ(Returns(RenderPlaneAtIncidence(85.0, Ideal())), 40 * 30);
  EXPECT_EQ(Returns(RenderPlaneAtIncidence(70.0, noise)), 40 * 30);  // control: below 80 deg
}

TEST(DepthRenderer, RangeLimitsDropReturns) {
  SensorNoiseModel noise;
  noise.min_range_m = 1.05;
  EXPECT_EQ(Returns(RenderPlaneAtIncidence(0.0, noise)), 0);  // the plane is 1 m away
  noise.min_range_m = 0.15;
  noise.max_range_m = 0.95;
  EXPECT_EQ(Returns(RenderPlaneAtIncidence(0.0, noise)), 0);
  noise.max_range_m = 1.05;
  EXPECT_EQ(Returns(RenderPlaneAtIncidence(0.0, noise)), 40 * 30);
}

// A 20 cm box on a table seen from 0.6 m straight above; the box is to the +x_C side of the
// optical axis, so the camera sees the table right next to its -x_C face. The projector sits at
// +baseline along x_C, so the box's shadow falls on the table on its -x_C side: a table point at
// x_W = x sees the projector along a line that, at the box top (1/3 of the way up), is at
// x + (0.075 - x) / 3, inside the box (x_W >= 0.05) for x > 0.0375.
TEST(DepthRenderer, ProjectorShadowFallsOnTheSideAwayFromTheProjector) {
  DepthRenderer renderer;
  const int table = renderer.AddBody(Plane(1.0f));
  renderer.AddBody(Box({0.05f, -0.05f, 0.0f}, {0.10f, 0.05f, 0.2f}));
  const PinholeCamera cam;
  const Eigen::Isometry3d X_WC = LookAt({0, 0, 0.6}, {0, 0, 0}, Eigen::Vector3d::UnitY());
  ASSERT_TRUE(X_WC.linear().col(0).isApprox(Eigen::Vector3d::UnitX()));  // x_C = x_W
  const RenderedFrame ideal = renderer.Render(cam, X_WC, Ideal(), 1);
  SensorNoiseModel noise;
  const RenderedFrame shadowed = renderer.Render(cam, X_WC, noise, 1);
  noise.projector_shadow = false;
  const RenderedFrame unshadowed = renderer.Render(cam, X_WC, noise, 1);
  int in_shadow = 0, in_shadow_dropped = 0, lit = 0, lit_dropped = 0, unshadowed_dropped = 0;
  for (int row = 0; row < cam.height_px; ++row) {
    for (int col = 0; col < cam.width_px; ++col) {
      const std::size_t i = std::size_t(row) * cam.width_px + col;
      if (ideal.body_id[i] != table) continue;
      const Eigen::Vector3d p_W =
          X_WC.translation() + ideal.depth_m[i] * PixelRay_W(cam, X_WC, col, row);
      if (std::abs(p_W.y()) > 0.04 || p_W.x() > 0.049) continue;
      unshadowed_dropped += std::isnan(unshadowed.depth_m[i]);
      if (p_W.x() > 0.040) {
        ++in_shadow;
        in_shadow_dropped += std::isnan(shadowed.depth_m[i]);
      } else if (p_W.x() > -0.2 && p_W.x() < 0.03) {
        ++lit;
        lit_dropped += std::isnan(shadowed.depth_m[i]);
      }
    }
  }
  EXPECT_GT(in_shadow, 100);
  EXPECT_EQ(in_shadow_dropped, in_shadow);
  EXPECT_GT(lit, 1000);
  EXPECT_EQ(lit_dropped, 0);
  EXPECT_EQ(unshadowed_dropped, 0);
  // body_id keeps the ideal hit where the sensor dropped the return.
  EXPECT_EQ(shadowed.body_id, ideal.body_id);
}

TEST(DepthRenderer, DeterministicForAnyThreadCountAndSeedDependent) {
  DepthRenderer renderer;
  renderer.AddBody(Plane(1.0f));
  const int sphere = renderer.AddBody(Icosphere(0.05f, 3));
  renderer.SetPose(sphere, Eigen::Isometry3d(Eigen::Translation3d(0.02, 0.01, 0.05)));
  const PinholeCamera cam;
  const Eigen::Isometry3d X_WC = LookAt({0.3, -0.3, 0.5}, {0, 0, 0});
  const SensorNoiseModel noise;
  const RenderedFrame one = renderer.Render(cam, X_WC, noise, 7, 1);
  auto same_bytes = [](const RenderedFrame& a, const RenderedFrame& b) {
    return a.depth_m.size() == b.depth_m.size() &&
           std::memcmp(a.depth_m.data(), b.depth_m.data(), a.depth_m.size() * sizeof(float)) == 0 &&
           a.rgb == b.rgb && a.body_id == b.body_id;
  };
  EXPECT_TRUE(same_bytes(one, renderer.Render(cam, X_WC, noise, 7, 2)));
  EXPECT_TRUE(same_bytes(one, renderer.Render(cam, X_WC, noise, 7, 5)));
  EXPECT_TRUE(same_bytes(one, renderer.Render(cam, X_WC, noise, 7, 1)));
  const RenderedFrame other = renderer.Render(cam, X_WC, noise, 8, 2);
  EXPECT_FALSE(same_bytes(one, other));
  EXPECT_EQ(one.body_id, other.body_id);  // only the noise differs
  EXPECT_EQ(one.rgb, other.rgb);
}

TEST(DepthRendererDeathTest, BadInputIsACallerBug) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  DepthRenderer renderer;
  renderer.AddBody(Plane(1.0f));
  EXPECT_DEATH(renderer.SetPose(1, Eigen::Isometry3d::Identity()), "body_id out of range");
  EXPECT_DEATH(renderer.SetVisible(-1, false), "body_id out of range");
  Eigen::Isometry3d nan_pose = Eigen::Isometry3d::Identity();
  nan_pose.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_DEATH(renderer.SetPose(0, nan_pose), "rigid");
  PinholeCamera bad;
  bad.width_px = 0;
  EXPECT_DEATH(renderer.Render(bad, Eigen::Isometry3d::Identity(), Ideal(), 1), "size");
  bad = {};
  bad.fx_px = 0.0;
  EXPECT_DEATH(renderer.Render(bad, Eigen::Isometry3d::Identity(), Ideal(), 1), "focal");
  SensorNoiseModel noise;
  noise.baseline_m = -1;
  EXPECT_DEATH(renderer.Render({}, Eigen::Isometry3d::Identity(), noise, 1), "noise.baseline_m");
  RenderMesh broken = Plane(1.0f);
  broken.mesh.triangles.push_back({0, 1, 9});
  EXPECT_DEATH(renderer.AddBody(broken), "index out of range");
  EXPECT_DEATH(LookAt({0, 0, 1}, {0, 0, 0}, Eigen::Vector3d::UnitZ()), "parallel");
}

}  // namespace
}  // namespace graspd::sim

#include "core/completion/support_extrusion.h"

#include <vector>

#include <gtest/gtest.h>

namespace graspd {
namespace {

// A 6 x 4 x 3 cm box on the table z = 0 (x in [-3, 3] cm, y in [-2, 2] cm), seen from a sensor
// at (0, -0.5, 0.5): the view shows the top and the front face (y = -2 cm) and the table around,
// never the back face (y = +2 cm) nor the table right behind the box (its shadow).
struct View {
  std::vector<Eigen::Vector3f> object, scene;
  Eigen::Vector3d sensor{0, -0.5, 0.5};
};

// The first hit of the ray from the sensor through `p` on the box or the table.
View RenderBox() {
  View v;
  const double hx = 0.03, hy = 0.02, h = 0.03;
  for (double x = -0.15; x <= 0.15; x += 0.002) {
    for (double y = -0.15; y <= 0.15; y += 0.002) {
      // A ray towards the table point (x, y, 0); intersect with the box's top and front first.
      const Eigen::Vector3d target(x, y, 0);
      const Eigen::Vector3d d = (target - v.sensor).normalized();
      double best = (target - v.sensor).norm();
      bool on_object = false;
      const double t_top = (h - v.sensor.z()) / d.z();
      const Eigen::Vector3d top = v.sensor + t_top * d;
      if (std::abs(top.x()) <= hx && std::abs(top.y()) <= hy && t_top < best) {
        best = t_top;
        on_object = true;
      }
      const double t_front = (-hy - v.sensor.y()) / d.y();
      const Eigen::Vector3d front = v.sensor + t_front * d;
      if (std::abs(front.x()) <= hx && front.z() >= 0 && front.z() <= h && t_front < best) {
        best = t_front;
        on_object = true;
      }
      const Eigen::Vector3f hit = (v.sensor + best * d).cast<float>();
      v.scene.push_back(hit);
      if (on_object) v.object.push_back(hit);
    }
  }
  return v;
}

TEST(SupportExtrusionTest, HypothesisesTheHiddenBackFaceNotTheSeenTable) {
  const View v = RenderBox();
  ASSERT_GT(v.object.size(), 100u);
  const FreeSpaceMap free_space(v.scene, v.sensor);
  Plane table;  // z = 0, normal +z
  const ExtrudedSurface s = ExtrudeToSupport(v.object, table, free_space);
  ASSERT_GT(s.hypothesised_F.size(), 50u);
  EXPECT_GT(s.carved, 0u);
  EXPECT_EQ(s.wall_points, s.carved + s.hypothesised_F.size());
  std::size_t back = 0;
  for (const Eigen::Vector3f& p : s.hypothesised_F) {
    // Every hypothesis lies on the box's outline, between the table and the top.
    EXPECT_GE(p.z(), 0.0f);
    EXPECT_LE(p.z(), 0.0301f);
    EXPECT_LE(std::abs(p.x()), 0.0301f);
    EXPECT_LE(std::abs(p.y()), 0.0201f);
    if (p.y() > 0.017f) ++back;  // the seen top ends short of the edge (ray spacing)
  }
  // The back face, 6 x 3 cm at 4 mm spacing: about 15 x 7 points; carving keeps it.
  EXPECT_GT(back, 60u);
}

TEST(SupportExtrusionTest, AWallTheSensorSawThroughIsCarved) {
  const View v = RenderBox();
  const FreeSpaceMap free_space(v.scene, v.sensor);
  // The object's points shifted 5 cm towards the sensor: their hull's walls stand where the
  // view saw the table, so most of them are carved away.
  std::vector<Eigen::Vector3f> ghost = v.object;
  for (Eigen::Vector3f& p : ghost) p.y() -= 0.05f;
  const ExtrudedSurface s = ExtrudeToSupport(ghost, Plane{}, free_space);
  EXPECT_GT(s.carved, s.wall_points / 2);
}

TEST(SupportExtrusionTest, TooFewOrFlatPointsHypothesiseNothing) {
  const FreeSpaceMap free_space({}, Eigen::Vector3d::Zero());
  EXPECT_TRUE(ExtrudeToSupport({}, Plane{}, free_space).hypothesised_F.empty());
  const std::vector<Eigen::Vector3f> flat = {
      {0, 0, 0.001f}, {0.01f, 0, 0.001f}, {0, 0.01f, 0.001f}};
  EXPECT_TRUE(ExtrudeToSupport(flat, Plane{}, free_space).hypothesised_F.empty());
}

}  // namespace
}  // namespace graspd

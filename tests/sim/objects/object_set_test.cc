#include "sim/objects/object_set.h"

#include <gtest/gtest.h>

#include "sim/objects/mass_properties.h"
#include "sim/objects/urdf_fields.h"
#include "tests/sim/support/box_object.h"
#include "tests/support/test_data.h"

namespace graspd::sim {
namespace {

TEST(MassPropertiesTest, BoxMatchesTheClosedForm) {
  const MassProperties m = ConvexPiecesMassProperties({testing::BoxMesh(0.1, 0.2, 0.3)}, 6.0);
  EXPECT_NEAR(m.volume_m3, 0.006, 1e-7);
  EXPECT_NEAR(m.center_of_mass.z(), 0.15, 1e-7);
  EXPECT_NEAR(m.center_of_mass.x(), 0.0, 1e-7);
  // I_xx = m (b^2 + c^2) / 12.
  EXPECT_NEAR(m.inertia_kgm2(0, 0), 6.0 * (0.04 + 0.09) / 12, 1e-7);
  EXPECT_NEAR(m.inertia_kgm2(1, 1), 6.0 * (0.01 + 0.09) / 12, 1e-7);
  EXPECT_NEAR(m.inertia_kgm2(2, 2), 6.0 * (0.01 + 0.04) / 12, 1e-7);
  EXPECT_NEAR(m.inertia_kgm2(0, 1), 0.0, 1e-7);
}

TEST(MassPropertiesTest, WindingDoesNotMatter) {
  TriangleMesh flipped = testing::BoxMesh(0.1, 0.1, 0.1);
  for (auto& t : flipped.triangles) std::swap(t[1], t[2]);
  flipped.triangles[0] = {0, 1, 2};  // one face wound the other way as well
  const MassProperties m = ConvexPiecesMassProperties({flipped}, 1.0);
  EXPECT_NEAR(m.volume_m3, 0.001, 1e-7);
}

TEST(SplitConnectedPartsTest, SeparatesPiecesThatShareNoVertex) {
  TriangleMesh two = testing::BoxMesh(0.1, 0.1, 0.1);
  const TriangleMesh other = testing::BoxMesh(0.1, 0.1, 0.1, 0.5);
  for (const auto& v : other.vertices) two.vertices.push_back(v);
  for (const auto& t : other.triangles) two.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  const auto parts = SplitConnectedParts(two);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].vertices.size(), 8u);
  EXPECT_EQ(parts[1].triangles.size(), 12u);
  EXPECT_GT(parts[1].vertices[0].z(), 0.4f);
}

TEST(UrdfFieldsTest, ReadsMassFrictionAndMeshes) {
  const auto f = ParseUrdfFields(
      R"(<robot><link><contact><lateral_friction value="0.8"/></contact><inertial><mass value=".349"/>)"
      R"(</inertial><visual><geometry><mesh filename="v.obj" scale="1 1 1"/></geometry></visual>)"
      R"(<collision><geometry><mesh filename="c.obj"/></geometry></collision></link></robot>)",
      "m.urdf");
  ASSERT_TRUE(f.ok()) << f.error().ToString();
  EXPECT_DOUBLE_EQ(f.value().mass_kg, 0.349);
  EXPECT_DOUBLE_EQ(*f.value().lateral_friction, 0.8);
  EXPECT_EQ(f.value().visual_mesh, "v.obj");
  EXPECT_EQ(f.value().collision_mesh, "c.obj");
}

TEST(UrdfFieldsTest, NamesTheBadField) {
  const auto no_mass =
      ParseUrdfFields("<robot><collision><mesh filename=\"c.obj\"/></collision></robot>", "m.urdf");
  ASSERT_FALSE(no_mass.ok());
  EXPECT_EQ(no_mass.error().field, "m.urdf.mass");
  const auto bad = ParseUrdfFields(
      "<mass value=\"-1\"/><collision><mesh filename=\"c.obj\"/></collision>", "m.urdf");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().field, "m.urdf.mass");
  const auto no_collision = ParseUrdfFields("<mass value=\"1\"/>", "m.urdf");
  ASSERT_FALSE(no_collision.ok());
  EXPECT_EQ(no_collision.error().field, "m.urdf.collision");
}

TEST(ObjectSetTest, LoadsTheTwelveYcbObjects) {
  const auto dir = graspd::testing::DataPath("meshes/ycb");
  GRASPD_REQUIRE_DATA(dir);
  const auto set = LoadObjectSet(dir.string());
  ASSERT_TRUE(set.ok()) << set.error().ToString();
  ASSERT_EQ(set.value().size(), 12u);
  EXPECT_EQ(set.value().front().name, "YcbBanana");
  for (const ObjectModel& o : set.value()) {
    EXPECT_GT(o.mass_kg, 0.01) << o.name;
    EXPECT_FALSE(o.collision_parts.empty()) << o.name;
    EXPECT_FALSE(o.visual.mesh.triangles.empty()) << o.name;
    EXPECT_TRUE(o.urdf_friction.has_value()) << o.name;
    EXPECT_GT(o.principal_inertia_kgm2.minCoeff(), 0.0) << o.name;
    // The centre of mass lies inside the bounds.
    EXPECT_TRUE((o.X_OB.translation().array() >= o.bounds_min_O.array()).all()) << o.name;
    EXPECT_TRUE((o.X_OB.translation().array() <= o.bounds_max_O.array()).all()) << o.name;
  }
  const auto by_name = [&](const std::string& n) {
    return *std::find_if(set.value().begin(), set.value().end(),
                         [&](const ObjectModel& o) { return o.name == n; });
  };
  EXPECT_EQ(by_name("YcbMediumClamp").collision_parts.size(), 33u);  // V-HACD pieces, split apart
  EXPECT_DOUBLE_EQ(by_name("YcbPowerDrill").mass_kg, 0.895);
  EXPECT_TRUE(by_name("YcbBanana").visual.texture != nullptr);  // the one texture upstream ships
  EXPECT_EQ(by_name("YcbBanana").visual.corner_uv.size(),
            by_name("YcbBanana").visual.mesh.triangles.size() * 3);
  EXPECT_TRUE(by_name("YcbTomatoSoupCan").has_visual_mesh);
  EXPECT_FALSE(by_name("YcbPear").has_visual_mesh);
}

TEST(ObjectSetTest, MissingFolderIsAnError) {
  const auto set = LoadObjectSet("/nonexistent/objects");
  ASSERT_FALSE(set.ok());
  EXPECT_EQ(set.error().field, "object_set");
}

}  // namespace
}  // namespace graspd::sim

// Hand-built scenes for the antipodal sampler: a box and a cylinder on a
// table, a too-wide object, a neighbouring obstacle, frictionless contacts,
// determinism, and bad input.
#include "core/antipodal/antipodal_grasp_sampler.h"

#include <gtest/gtest.h>

#include <atomic>
#include <limits>

#include "tests/core/antipodal/grasp_checks.h"

namespace graspd {
namespace {

using testing::BoxSurface;
using testing::CylinderSurface;

const Plane kTable{Eigen::Vector3d::UnitZ(), 0.0};
const Eigen::Vector3d kSensor(0.3, 0.2, 0.6);
// Half the default 3 mm voxel, rounded up: how far the sampler's voxel
// centroids may sit from the raw points the checks use.
constexpr double kVoxelTolerance = 0.002;

// A 5 x 5 x 10 cm box standing on the table, 2 mm sampling, 0.5 mm noise.
std::vector<Eigen::Vector3f> TallBox() {
  auto pts = BoxSurface({-0.025f, -0.025f, 0.0f}, {0.025f, 0.025f, 0.1f}, 0.002f);
  testing::AddNoise(&pts, 0.0005f, 11);
  return pts;
}

bool InsideTallBox(const Eigen::Vector3d& p) {
  return std::abs(p.x()) < 0.025 && std::abs(p.y()) < 0.025 && p.z() > 0 && p.z() < 0.1;
}

struct Scene {
  PointCloud object, scene;
};

Scene OnTable(std::vector<Eigen::Vector3f> object) {
  Scene s;
  std::vector<Eigen::Vector3f> all = testing::TablePatch(0.15f, 0.004f);
  testing::AddNoise(&all, 0.0005f, 5);
  all.insert(all.end(), object.begin(), object.end());
  s.object = PointCloud::Unorganized(std::move(object));
  s.scene = PointCloud::Unorganized(std::move(all));
  return s;
}

AntipodalRequest RequestFor(const Scene& s) {
  AntipodalRequest r;
  r.object = &s.object;
  r.scene = &s.scene;
  r.support_plane_F = kTable;
  r.sensor_origin_F = kSensor;
  r.object_id = 4;
  return r;
}

void ExpectWellFormed(const AntipodalResult& result, const AntipodalRequest& request,
                      const std::function<bool(const Eigen::Vector3d&)>& inside) {
  const Gripper& g = request.gripper;
  double last_score = 2;
  for (const Grasp& grasp : result.grasps) {
    EXPECT_TRUE(testing::IsRotation(grasp.X_FG.linear()));
    EXPECT_EQ(grasp.planner, "antipodal");
    EXPECT_EQ(grasp.object_id, request.object_id);
    EXPECT_DOUBLE_EQ(grasp.force_n, g.max_force_n);
    EXPECT_GE(grasp.score, 0.0);
    EXPECT_LE(grasp.score, 1.0);
    EXPECT_LE(grasp.score, last_score);
    last_score = grasp.score;
    EXPECT_LE(grasp.opening_m, g.max_opening_m + 1e-9);
    EXPECT_GE(grasp.opening_m, g.min_opening_m);
    EXPECT_TRUE(testing::JawsStraddle(grasp, inside)) << grasp.X_FG.matrix();
    EXPECT_GE(testing::PointsInClosingRegion(grasp, g, request.object->points), 10);
    // The opening is the held points' extent across the jaws plus the margin.
    EXPECT_NEAR(
        grasp.opening_m,
        testing::ExtentInClosingRegion(grasp, g, request.object->points) + g.opening_margin_m,
        2 * kVoxelTolerance);
    EXPECT_EQ(testing::PointsInFingers(grasp, g, request.scene->points, kVoxelTolerance), 0);
    for (const auto& box : testing::FingerBoxes(grasp, g)) {
      EXPECT_GE(testing::LowestAbove(grasp, box, kTable), 0.005 - 1e-6);
    }
    const bool top = grasp.X_FG.linear().col(2).dot(-Eigen::Vector3d::UnitZ()) >= std::sqrt(0.5);
    EXPECT_EQ(grasp.approach, top ? ApproachKind::kTop : ApproachKind::kSide);
  }
}

TEST(AntipodalGraspSampler, BoxOnTableGraspsStraddleTheBox) {
  const Scene s = OnTable(TallBox());
  const AntipodalRequest request = RequestFor(s);
  const auto result = SampleAntipodalGrasps(request, {});
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  EXPECT_FALSE(result->grasps.empty()) << result->reason;
  EXPECT_LE(result->grasps.size(), 32u);
  EXPECT_GE(result->candidates, 100u);
  ExpectWellFormed(*result, request, InsideTallBox);
  // Never closing along the 10 cm height.
  for (const Grasp& g : result->grasps) EXPECT_LT(std::abs(g.X_FG.linear().col(0).z()), 0.5);
  AntipodalSamplerConfig all;
  all.max_grasps = 1000;
  const auto every = SampleAntipodalGrasps(request, all);
  ASSERT_TRUE(every.ok());
  bool any_top = false, any_side = false;
  for (const Grasp& g : every->grasps) {
    any_top |= g.approach == ApproachKind::kTop;
    any_side |= g.approach == ApproachKind::kSide;
  }
  EXPECT_TRUE(any_top);
  EXPECT_TRUE(any_side);
  ASSERT_EQ(result->timings.size(), 5u);
}

TEST(AntipodalGraspSampler, CylinderOnTableGraspsStraddleTheCylinder) {
  auto pts = CylinderSurface(0.0f, 0.0f, 0.03f, 0.12f, 0.002f);
  testing::AddNoise(&pts, 0.0005f, 12);
  const Scene s = OnTable(std::move(pts));
  const AntipodalRequest request = RequestFor(s);
  const auto result = SampleAntipodalGrasps(request, {});
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  EXPECT_FALSE(result->grasps.empty()) << result->reason;
  ExpectWellFormed(*result, request, [](const Eigen::Vector3d& p) {
    return p.head<2>().norm() < 0.03 && p.z() > 0 && p.z() < 0.12;
  });
  // Across the 6 cm diameter, never along the 12 cm height.
  for (const Grasp& g : result->grasps) {
    EXPECT_LT(g.opening_m, 0.06 / g.X_FG.linear().col(0).head<2>().norm() + 0.03);
    EXPECT_LT(std::abs(g.X_FG.linear().col(0).z()), 0.5) << "closing along the axis";
  }
}

TEST(AntipodalGraspSampler, ObjectWiderThanTheStrokeGivesNoGraspsAndAReason) {
  auto pts = BoxSurface({-0.075f, -0.075f, -0.075f}, {0.075f, 0.075f, 0.075f}, 0.004f, true);
  const PointCloud cube = PointCloud::Unorganized(std::move(pts));
  AntipodalRequest request;
  request.object = &cube;
  request.sensor_origin_F = {0.4, 0.3, 0.5};
  const auto result = SampleAntipodalGrasps(request, {});
  ASSERT_TRUE(result.ok()) << result.error().ToString();
  EXPECT_TRUE(result->grasps.empty());
  EXPECT_NE(result->reason.find("no hand passed"), std::string::npos) << result->reason;
  EXPECT_GT(result->rejected_too_wide, 0u);
}

TEST(AntipodalGraspSampler, NeighbouringObstacleRejectsHandsThroughIt) {
  // A wall 8 mm beside the box's +x face: a finger there (5 to 15 mm out)
  // would go through it.
  auto wall = BoxSurface({0.033f, -0.06f, 0.0f}, {0.043f, 0.06f, 0.12f}, 0.003f);
  Scene free_scene = OnTable(TallBox());
  Scene walled = free_scene;
  walled.scene.points.insert(walled.scene.points.end(), wall.begin(), wall.end());
  walled.scene.width = static_cast<std::uint32_t>(walled.scene.points.size());
  AntipodalSamplerConfig config;
  config.max_grasps = 1000;
  config.dedupe_distance_m = 0;

  const auto open = SampleAntipodalGrasps(RequestFor(free_scene), config);
  const auto blocked = SampleAntipodalGrasps(RequestFor(walled), config);
  ASSERT_TRUE(open.ok() && blocked.ok());
  const Gripper gripper;
  auto through_wall = [&](const AntipodalResult& r) {
    int n = 0;
    for (const Grasp& g : r.grasps)
      n += testing::PointsInFingers(g, gripper, wall, kVoxelTolerance) > 0;
    return n;
  };
  EXPECT_GT(through_wall(*open), 0) << "the wall must be in the way of some free-space grasps";
  EXPECT_EQ(through_wall(*blocked), 0);
  EXPECT_GT(blocked->rejected_collision, open->rejected_collision);
  EXPECT_FALSE(blocked->grasps.empty()) << blocked->reason;
  ExpectWellFormed(*blocked, RequestFor(walled), InsideTallBox);
}

TEST(AntipodalGraspSampler, FrictionlessContactsGiveFewerGrasps) {
  const Scene s = OnTable(TallBox());
  AntipodalSamplerConfig config;
  config.max_grasps = 1000;
  const auto with_friction = SampleAntipodalGrasps(RequestFor(s), config);
  config.friction_coefficient = 0.0;
  const auto frictionless = SampleAntipodalGrasps(RequestFor(s), config);
  ASSERT_TRUE(with_friction.ok() && frictionless.ok());
  EXPECT_LT(frictionless->grasps.size(), with_friction->grasps.size());
  EXPECT_GT(frictionless->rejected_not_antipodal, with_friction->rejected_not_antipodal);
}

TEST(AntipodalGraspSampler, DeterministicPerSeed) {
  const Scene s = OnTable(TallBox());
  AntipodalSamplerConfig config;
  const auto a = SampleAntipodalGrasps(RequestFor(s), config);
  const auto b = SampleAntipodalGrasps(RequestFor(s), config);
  config.seed = 8;
  const auto c = SampleAntipodalGrasps(RequestFor(s), config);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  ASSERT_EQ(a->grasps.size(), b->grasps.size());
  for (std::size_t i = 0; i < a->grasps.size(); ++i) {
    EXPECT_TRUE(a->grasps[i].X_FG.isApprox(b->grasps[i].X_FG, 0.0));
    EXPECT_EQ(a->grasps[i].score, b->grasps[i].score);
  }
  EXPECT_EQ(a->candidates, b->candidates);
  bool differs = a->grasps.size() != c->grasps.size();
  for (std::size_t i = 0; !differs && i < a->grasps.size(); ++i) {
    differs = !a->grasps[i].X_FG.isApprox(c->grasps[i].X_FG);
  }
  EXPECT_TRUE(differs) << "another seed samples other points";
}

TEST(AntipodalGraspSampler, NonFinitePointsAreSkipped) {
  const Scene s = OnTable(TallBox());
  Scene holes = s;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (PointCloud* c : {&holes.object, &holes.scene}) {
    // Built by fill and copy: GCC 12 misreads insert/push_back here (-Wnull-dereference).
    std::vector<Eigen::Vector3f> pts(c->points.size() + 2, Eigen::Vector3f(nan, 0, 0));
    std::copy(c->points.begin(), c->points.end(), pts.begin() + 1);
    pts.back().y() = std::numeric_limits<float>::infinity();
    *c = PointCloud::Unorganized(std::move(pts));
  }
  const auto clean = SampleAntipodalGrasps(RequestFor(s), {});
  const auto holed = SampleAntipodalGrasps(RequestFor(holes), {});
  ASSERT_TRUE(clean.ok() && holed.ok());
  ASSERT_EQ(clean->grasps.size(), holed->grasps.size());
  for (std::size_t i = 0; i < clean->grasps.size(); ++i) {
    EXPECT_TRUE(clean->grasps[i].X_FG.isApprox(holed->grasps[i].X_FG, 1e-6));
  }
}

TEST(AntipodalGraspSampler, EmptyOrTinyObjectIsOkWithAReason) {
  const PointCloud empty;
  AntipodalRequest request;
  request.object = &empty;
  auto result = SampleAntipodalGrasps(request, {});
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(result->grasps.empty());
  EXPECT_FALSE(result->reason.empty());

  const PointCloud few = PointCloud::Unorganized({{0, 0, 0}, {0.01f, 0, 0}, {0, 0.01f, 0}});
  request.object = &few;
  result = SampleAntipodalGrasps(request, {});
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(result->grasps.empty());
  EXPECT_FALSE(result->reason.empty());
}

TEST(AntipodalGraspSampler, BadInputIsAnInvalidArgumentNamingTheField) {
  const Scene s = OnTable(TallBox());
  auto field_of = [](const AntipodalRequest& r, const AntipodalSamplerConfig& c) {
    const auto result = SampleAntipodalGrasps(r, c);
    EXPECT_FALSE(result.ok());
    if (result.ok()) return std::string("<ok>");
    EXPECT_EQ(result.error().code, ErrorCode::kInvalidArgument);
    EXPECT_FALSE(result.error().message.empty());
    return result.error().field;
  };
  AntipodalRequest r = RequestFor(s);
  r.object = nullptr;
  EXPECT_EQ(field_of(r, {}), "object");

  PointCloud inconsistent = s.object;
  inconsistent.width += 1;
  r = RequestFor(s);
  r.object = &inconsistent;
  EXPECT_EQ(field_of(r, {}), "object");
  r = RequestFor(s);
  r.scene = &inconsistent;
  EXPECT_EQ(field_of(r, {}), "scene");

  r = RequestFor(s);
  r.gripper.max_opening_m = -1;
  EXPECT_EQ(field_of(r, {}), "gripper.max_opening_m");
  r = RequestFor(s);
  r.gripper.finger_width_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(field_of(r, {}), "gripper.finger_width_m");
  r = RequestFor(s);
  r.support_plane_F = Plane{Eigen::Vector3d::Zero(), 0.0};
  EXPECT_EQ(field_of(r, {}), "support_plane.normal");
  r = RequestFor(s);
  r.sensor_origin_F.x() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(field_of(r, {}), "sensor_origin");

  r = RequestFor(s);
  AntipodalSamplerConfig c;
  c.num_samples = 0;
  EXPECT_EQ(field_of(r, c), "num_samples");
  c = {};
  c.normal_radius_m = 0;
  EXPECT_EQ(field_of(r, c), "normal_radius_m");
  c = {};
  c.friction_coefficient = -0.1;
  EXPECT_EQ(field_of(r, c), "friction_coefficient");
  c = {};
  c.voxel_size_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(field_of(r, c), "voxel_size_m");
  c = {};
  c.max_grasps = 0;
  EXPECT_EQ(field_of(r, c), "max_grasps");
}

TEST(AntipodalGraspSampler, StopTokenStopsTheEvaluation) {
  const Scene s = OnTable(TallBox());
  std::atomic<int> polls{0};
  const StopToken stop([&]() -> std::optional<ErrorCode> {
    if (++polls > 3) return ErrorCode::kCancelled;
    return std::nullopt;
  });
  const auto result = SampleAntipodalGrasps(RequestFor(s), {}, stop);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kCancelled);
  EXPECT_NE(result.error().message.find("evaluation"), std::string::npos);
}

}  // namespace
}  // namespace graspd

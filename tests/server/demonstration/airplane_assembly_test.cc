// Pipeline E end to end on a synthetic two-part assembly: the two ailerons of
// the mini fixed-wing model, B stacked on A and slid along A's span over 20
// frames. Marker images are rendered from the true poses (one marker per part,
// one on a glove holding B); the contact and grasp maps the server reports are
// checked against the true geometry.
#include <algorithm>

#include <gtest/gtest.h>

#include "core/mesh/triangle_mesh.h"
#include "tests/server/demonstration/assembly_scene.h"
#include "tests/server/demonstration/demonstration_stream.h"
#include "tests/server/test_server.h"
#include "tests/support/test_data.h"

namespace graspd::server::testing {
namespace {

using graspd::testing::AileronAssembly;
using graspd::testing::MakeAileronAssembly;

constexpr double kGraspRadius = 0.008;
constexpr double kContactRadius = 0.004;

double NearestDistance(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3f>& cloud,
                       const Pose& X) {
  double best = 1e9;
  for (const Eigen::Vector3f& q : cloud) best = std::min(best, (p - X * q.cast<double>()).norm());
  return best;
}

// Fraction of `part`'s contact points within 2 r_c (r_c of the true contact
// region) of the other part at its true relative pose in some frame.
double ContactPrecision(const v1::PartMaps& part, const v1::PartMaps& other,
                        const std::vector<Pose>& X_self_other, int* contacts) {
  const std::vector<Eigen::Vector3f> points = ModelPoints(part);
  const std::vector<Eigen::Vector3f> other_points = ModelPoints(other);
  int good = 0;
  *contacts = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (part.contact_counts(static_cast<int>(i)) <= 0) continue;
    ++*contacts;
    for (const Pose& X : X_self_other) {
      if (NearestDistance(points[i].cast<double>(), other_points, X) <= 2 * kContactRadius) {
        ++good;
        break;
      }
    }
  }
  return *contacts == 0 ? 0.0 : static_cast<double>(good) / *contacts;
}

TEST(AirplaneAssemblyTest, ContactAndGraspMapsMatchTheTrueGeometry) {
  const auto dir = graspd::testing::DataPath("meshes/airplane_assembly/mini_fixedwing_02");
  GRASPD_REQUIRE_DATA(dir / "aileron_left.stl");
  Result<AileronAssembly> assembly =
      MakeAileronAssembly(graspd::testing::ReadFileBytes(dir / "aileron_left.stl"),
                          graspd::testing::ReadFileBytes(dir / "aileron_right.stl"), 20);
  ASSERT_TRUE(assembly.ok()) << assembly.error().ToString();
  v1::DemonstrationSetup setup = assembly->Setup(kGraspRadius, kContactRadius, 6000);

  TestServer server;
  StreamOutcome out = RunDemonstration(server.channel(), assembly->Requests(setup));
  ASSERT_TRUE(out.status.ok()) << out.status.error_message();
  ASSERT_TRUE(out.result.has_value());
  ASSERT_EQ(out.progress.size(), 20u);
  std::vector<double> frame_ms;
  for (const v1::DemonstrationProgress& p : out.progress) {
    EXPECT_GT(p.processing_ms(), 0.0);
    frame_ms.push_back(p.processing_ms());
    EXPECT_TRUE(p.glove_seen()) << "frame at " << p.timestamp_s();
    for (const v1::PartProgress& part : p.parts()) EXPECT_TRUE(part.seen()) << part.part_name();
  }
  // Reported, not asserted (bench/ measures speed).
  std::nth_element(frame_ms.begin(), frame_ms.begin() + frame_ms.size() / 2, frame_ms.end());
  RecordProperty("median_processing_ms", std::to_string(frame_ms[frame_ms.size() / 2]));
  const v1::DemonstrationResult& result = *out.result;
  ASSERT_EQ(result.parts_size(), 2);
  const v1::PartMaps& a = result.parts(0);
  const v1::PartMaps& b = result.parts(1);
  EXPECT_EQ(a.trajectory_size(), 20);
  // The markers put part A where it truly is (a few mm at 0.55 m).
  for (int k = 0; k < a.trajectory_size(); ++k) {
    const v1::Vector3& t = a.trajectory(k).pose().position();
    EXPECT_LT((Eigen::Vector3d(t.x(), t.y(), t.z()) - assembly->X_CA.translation()).norm(), 0.005);
  }

  std::vector<Pose> X_AB = assembly->X_AB, X_BA;
  for (const Pose& X : X_AB) X_BA.push_back(X.inverse());
  int contacts_a = 0, contacts_b = 0;
  EXPECT_GE(ContactPrecision(a, b, X_AB, &contacts_a), 0.9);
  EXPECT_GE(ContactPrecision(b, a, X_BA, &contacts_b), 0.9);
  EXPECT_GT(contacts_a, 20);
  EXPECT_GT(contacts_b, 20);

  // The grasp map of B lies under the fingertips; A, a slab away, is never grasped.
  const std::vector<Eigen::Vector3f> b_points = ModelPoints(b);
  std::vector<int> near_finger(assembly->p_BF.size(), 0);
  int grasped = 0;
  for (std::size_t i = 0; i < b_points.size(); ++i) {
    if (b.grasp_counts(static_cast<int>(i)) <= 0) continue;
    ++grasped;
    double nearest = 1e9;
    for (std::size_t f = 0; f < assembly->p_BF.size(); ++f) {
      const double d = (b_points[i].cast<double>() - assembly->p_BF[f]).norm();
      nearest = std::min(nearest, d);
      if (d <= kGraspRadius) ++near_finger[f];
    }
    EXPECT_LE(nearest, kGraspRadius + 0.003) << "grasp point " << i;
  }
  EXPECT_GT(grasped, 0);
  for (std::size_t f = 0; f < near_finger.size(); ++f)
    EXPECT_GT(near_finger[f], 0) << "finger " << f;
  for (float v : a.grasp_counts()) EXPECT_EQ(v, 0.0f);
  ASSERT_EQ(b.finger_summaries_size(), 3);
  EXPECT_GT(b.finger_summaries(0).area_m2(), 0.0);
  ASSERT_EQ(result.fingertips_size(), 3);
  EXPECT_EQ(result.fingertips(0).positions_size(), 20);
}

}  // namespace
}  // namespace graspd::server::testing

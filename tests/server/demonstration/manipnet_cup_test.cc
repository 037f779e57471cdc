// Pipeline E on real motion capture: ManipNet's cup1 (optical mocap of a right
// hand and a cup, decimetres, 120 Hz). The cup's poses come from cup1.bvh (the
// mocap pose source), the fingertips from rightHand.bvh's skeleton; every
// 10th frame is sent. The grasp map is checked against fingertip-to-point
// distances computed here by brute force.
#include <gtest/gtest.h>

#include <sstream>

#include "core/mesh/triangle_mesh.h"
#include "core/mocap/bvh.h"
#include "tests/server/demonstration/demonstration_stream.h"
#include "tests/server/test_server.h"
#include "tests/support/test_data.h"

namespace graspd::server::testing {
namespace {

// The cup mesh is 1.04 units tall and the hand's bones 0.3-0.5 units long:
// decimetres. The mesh is in the frame of cup1.bvh's root.
constexpr double kMetresPerUnit = 0.1;
constexpr double kGraspRadius = 0.01;
constexpr std::size_t kStride = 10;

std::string ScaledObj(const TriangleMesh& mesh, double scale) {
  std::ostringstream obj;
  obj.precision(9);
  for (const Eigen::Vector3f& v : mesh.vertices) {
    obj << "v " << v.x() * scale << " " << v.y() * scale << " " << v.z() * scale << "\n";
  }
  for (const auto& t : mesh.triangles) {
    obj << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  return obj.str();
}

TEST(ManipnetCupTest, GraspMapLiesWhereTheFingertipsCameNearTheCup) {
  const auto dir = graspd::testing::DataPath("glove/manipnet");
  GRASPD_REQUIRE_DATA(dir / "cup1/rightHand.bvh");
  Result<BvhMotion> hand = ReadBvh(graspd::testing::ReadFileBytes(dir / "cup1/rightHand.bvh"));
  Result<BvhMotion> cup = ReadBvh(graspd::testing::ReadFileBytes(dir / "cup1/cup1.bvh"));
  Result<TriangleMesh> mesh =
      ReadMesh(graspd::testing::ReadFileBytes(dir / "objects/cup1.obj"), MeshFormat::kObj);
  ASSERT_TRUE(hand.ok() && cup.ok() && mesh.ok());
  FingertipOptions options;
  options.metres_per_unit = kMetresPerUnit;
  Result<FingertipTrack> tips = FingertipPositions(*hand, options);
  ASSERT_TRUE(tips.ok()) << tips.error().ToString();
  ASSERT_EQ(tips->tip_joints.size(), 3u);
  const std::vector<Pose> X_WC = RootPoses(*cup, kMetresPerUnit);
  ASSERT_EQ(X_WC.size(), tips->positions.size());

  v1::DemonstrationSetup setup;
  setup.set_frame_id("mocap_world");
  setup.set_pose_source(v1::POSE_SOURCE_MOCAP);
  v1::DemonstrationPart* part = setup.add_parts();
  part->set_name("cup");
  part->mutable_mesh()->set_format(v1::MESH_FORMAT_OBJ);
  part->mutable_mesh()->set_data(ScaledObj(*mesh, kMetresPerUnit));
  for (const char* finger : {"thumb", "index", "middle"})
    setup.mutable_glove()->add_finger_names(finger);
  setup.set_grasp_radius_m(kGraspRadius);
  setup.set_contact_radius_m(0.005);
  setup.set_points_per_part(4000);

  std::vector<v1::AnalyzeDemonstrationRequest> requests = {SetupRequest(setup)};
  std::vector<std::size_t> frames;
  for (std::size_t k = 0; k < X_WC.size(); k += kStride) {
    const double t = static_cast<double>(k) * cup->frame_time_s;
    v1::AnalyzeDemonstrationRequest poses;
    poses.mutable_object_poses()->set_timestamp_s(t);
    v1::PartPose* pose = poses.mutable_object_poses()->add_part_poses();
    pose->set_part_name("cup");
    *pose->mutable_pose() = ProtoPose(X_WC[k]);
    requests.push_back(poses);
    requests.push_back(GloveRequest(t, tips->positions[k]));
    frames.push_back(k);
  }
  requests.push_back(FinishRequest());

  TestServer server;
  StreamOutcome out = RunDemonstration(server.channel(), requests);
  ASSERT_TRUE(out.status.ok()) << out.status.error_message();
  ASSERT_TRUE(out.result.has_value());
  ASSERT_EQ(out.progress.size(), frames.size());
  const v1::PartMaps& maps = out.result->parts(0);
  const std::vector<Eigen::Vector3f> points = ModelPoints(maps);
  ASSERT_EQ(points.size(), 4000u);

  // Brute force: per frame the points within r_g of some fingertip, in the cup frame.
  std::vector<int> frames_hit(points.size(), 0), finger_hits(points.size(), 0);
  int far_frames = 0;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const std::size_t k = frames[f];
    std::uint32_t hit_this_frame = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      int fingers = 0;
      for (const Eigen::Vector3d& p_WF : tips->positions[k]) {
        const Eigen::Vector3d p_CF = X_WC[k].inverse() * p_WF;
        if ((points[i].cast<double>() - p_CF).norm() <= kGraspRadius) ++fingers;
      }
      finger_hits[i] += fingers;
      if (fingers > 0) ++frames_hit[i], ++hit_this_frame;
    }
    EXPECT_EQ(out.progress[f].parts(0).grasp_points_hit(), hit_this_frame) << "frame " << k;
    if (hit_this_frame == 0) ++far_frames;
  }
  int grasped = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float v = maps.grasp_counts(static_cast<int>(i));
    EXPECT_GE(v, static_cast<float>(frames_hit[i])) << "point " << i;
    EXPECT_LE(v, static_cast<float>(finger_hits[i])) << "point " << i;
    EXPECT_EQ(v > 0, frames_hit[i] > 0) << "point " << i;
    if (v > 0) {
      ++grasped;
      EXPECT_GT(static_cast<unsigned char>(maps.grasp_equalized()[i]), 0);
    }
  }
  EXPECT_GT(grasped, 50);
  // The right hand leaves the cup for a long stretch (about frames 1400-2800).
  EXPECT_GT(far_frames, 100);
  EXPECT_EQ(maps.trajectory_size(), static_cast<int>(frames.size()));
  ASSERT_EQ(out.result->fingertips_size(), 3);
  EXPECT_EQ(out.result->fingertips(1).positions_size(), static_cast<int>(frames.size()));

  // Weighted by distance (1 - d / r_g per touch): never more than the plain count,
  // and the same points touched (up to points at the very rim, weight ~0).
  requests[0].mutable_setup()->set_weight_by_distance(true);
  StreamOutcome weighted = RunDemonstration(server.channel(), requests);
  ASSERT_TRUE(weighted.status.ok()) << weighted.status.error_message();
  const v1::PartMaps& w = weighted.result->parts(0);
  int weighted_touched = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int k = static_cast<int>(i);
    EXPECT_LE(w.grasp_counts(k), maps.grasp_counts(k) + 1e-4f) << "point " << i;
    if (w.grasp_counts(k) > 0) ++weighted_touched;
    if (maps.grasp_counts(k) == 0) {
      EXPECT_EQ(w.grasp_counts(k), 0.0f) << "point " << i;
    }
  }
  EXPECT_GE(weighted_touched, grasped * 9 / 10);
}

}  // namespace
}  // namespace graspd::server::testing

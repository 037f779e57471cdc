// AnalyzeDemonstration on bad input: each mistake ends the stream with the
// right code and a message naming the field; the server stays healthy.
#include <gtest/gtest.h>

#include "server/demonstration/demonstration_service.h"
#include "tests/server/demonstration/demonstration_stream.h"
#include "tests/server/test_server.h"

namespace graspd::server::testing {
namespace {

// A 5 cm cube.
std::string CubeObj() {
  return "v 0 0 0\nv 0.05 0 0\nv 0.05 0.05 0\nv 0 0.05 0\n"
         "v 0 0 0.05\nv 0.05 0 0.05\nv 0.05 0.05 0.05\nv 0 0.05 0.05\n"
         "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
         "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
}

v1::DemonstrationSetup MarkerSetup() {
  v1::DemonstrationSetup setup;
  v1::CameraIntrinsics* k = setup.mutable_camera();
  k->set_width_px(640);
  k->set_height_px(480);
  k->set_fx_px(600);
  k->set_fy_px(600);
  k->set_cx_px(319.5);
  k->set_cy_px(239.5);
  setup.mutable_dictionary()->set_name("DICT_6X6_250");
  v1::DemonstrationPart* part = setup.add_parts();
  part->set_name("cube");
  part->set_marker_id(3);
  part->set_marker_side_m(0.05);
  part->mutable_mesh()->set_format(v1::MESH_FORMAT_OBJ);
  part->mutable_mesh()->set_data(CubeObj());
  v1::DemonstrationGlove* glove = setup.mutable_glove();
  glove->set_marker_id(11);
  glove->set_marker_side_m(0.05);
  glove->add_finger_names("thumb");
  setup.set_grasp_radius_m(0.01);
  setup.set_contact_radius_m(0.005);
  setup.set_points_per_part(500);
  return setup;
}

v1::DemonstrationSetup MocapSetup() {
  v1::DemonstrationSetup setup = MarkerSetup();
  setup.set_pose_source(v1::POSE_SOURCE_MOCAP);
  return setup;
}

v1::AnalyzeDemonstrationRequest PosesRequest(double t, const std::string& part) {
  v1::AnalyzeDemonstrationRequest request;
  request.mutable_object_poses()->set_timestamp_s(t);
  v1::PartPose* pose = request.mutable_object_poses()->add_part_poses();
  pose->set_part_name(part);
  *pose->mutable_pose() = ProtoPose(Pose::Identity());
  return request;
}

const std::vector<Eigen::Vector3d> kTip = {Eigen::Vector3d(0.025, 0.025, 0.055)};

void ExpectStatus(const StreamOutcome& out, grpc::StatusCode code, const std::string& prefix) {
  EXPECT_EQ(out.status.error_code(), code) << out.status.error_message();
  EXPECT_EQ(out.status.error_message().rfind(prefix, 0), 0u)
      << "'" << out.status.error_message() << "' should start with '" << prefix << "'";
  EXPECT_FALSE(out.result.has_value());
}

class DemonstrationErrorsTest : public ::testing::Test {
 protected:
  // A whole good mocap session still works and health is SERVING.
  void ExpectHealthy() {
    EXPECT_EQ(CheckHealth(server_.channel(), kDemonstrationServiceName), 1);
    StreamOutcome out =
        RunDemonstration(server_.channel(), {SetupRequest(MocapSetup()), PosesRequest(0.0, "cube"),
                                             GloveRequest(0.0, kTip), FinishRequest()});
    ASSERT_TRUE(out.status.ok()) << out.status.error_message();
    ASSERT_TRUE(out.result.has_value());
    EXPECT_EQ(out.progress.size(), 1u);
    EXPECT_GT(out.progress[0].parts(0).grasp_points_hit(), 0u);
  }
  StreamOutcome Run(const std::vector<v1::AnalyzeDemonstrationRequest>& requests) {
    return RunDemonstration(server_.channel(), requests);
  }
  TestServer server_;
};

TEST_F(DemonstrationErrorsTest, FramesAndGloveSamplesBeforeSetupAreFailedPrecondition) {
  ExpectStatus(Run({FrameRequest(0.0, "png"), SetupRequest(MarkerSetup())}),
               grpc::StatusCode::FAILED_PRECONDITION, "setup: must be the first message");
  ExpectStatus(Run({GloveRequest(0.0, kTip)}), grpc::StatusCode::FAILED_PRECONDITION,
               "setup: must be the first message");
  ExpectStatus(Run({FinishRequest()}), grpc::StatusCode::FAILED_PRECONDITION,
               "setup: must be the first message");
  ExpectStatus(Run({}), grpc::StatusCode::FAILED_PRECONDITION, "setup: must be the first message");
  ExpectHealthy();
}

TEST_F(DemonstrationErrorsTest, UnknownMarkerIdsNameTheirField) {
  v1::DemonstrationSetup setup = MarkerSetup();
  setup.mutable_parts(0)->set_marker_id(250);  // DICT_6X6_250 has ids 0-249
  ExpectStatus(Run({SetupRequest(setup)}), grpc::StatusCode::INVALID_ARGUMENT,
               "setup.parts[0].marker_id");
  setup = MarkerSetup();
  setup.mutable_glove()->set_marker_id(1000);
  ExpectStatus(Run({SetupRequest(setup)}), grpc::StatusCode::INVALID_ARGUMENT,
               "setup.glove.marker_id");
  setup = MarkerSetup();
  setup.mutable_glove()->set_marker_id(3);  // the part's marker
  ExpectStatus(Run({SetupRequest(setup)}), grpc::StatusCode::INVALID_ARGUMENT,
               "setup.glove.marker_id");
  setup = MarkerSetup();
  setup.mutable_dictionary()->set_name("DICT_NOPE");
  ExpectStatus(Run({SetupRequest(setup)}), grpc::StatusCode::INVALID_ARGUMENT, "setup.dictionary");
  ExpectHealthy();
}

TEST_F(DemonstrationErrorsTest, MeshesThatDoNotParseNameThePart) {
  v1::DemonstrationSetup setup = MarkerSetup();
  setup.mutable_parts(0)->mutable_mesh()->set_data("v 0 0 zero\nf 1 2 3\n");
  ExpectStatus(Run({SetupRequest(setup)}), grpc::StatusCode::INVALID_ARGUMENT,
               "setup.parts[0].mesh");
  setup = MarkerSetup();
  setup.mutable_parts(0)->mutable_mesh()->set_format(v1::MESH_FORMAT_STL);
  setup.mutable_parts(0)->mutable_mesh()->set_data(std::string(84, '\0') + "truncated");
  ExpectStatus(Run({SetupRequest(setup)}), grpc::StatusCode::INVALID_ARGUMENT,
               "setup.parts[0].mesh");
  setup = MarkerSetup();
  setup.mutable_parts(0)->mutable_mesh()->set_format(v1::MESH_FORMAT_UNSPECIFIED);
  ExpectStatus(Run({SetupRequest(setup)}), grpc::StatusCode::INVALID_ARGUMENT,
               "setup.parts[0].mesh.format");
  ExpectHealthy();
}

TEST_F(DemonstrationErrorsTest, GloveSamplesOutOfTimeOrder) {
  ExpectStatus(Run({SetupRequest(MocapSetup()), GloveRequest(1.0, kTip), GloveRequest(0.5, kTip),
                    FinishRequest()}),
               grpc::StatusCode::INVALID_ARGUMENT, "glove_sample.timestamp_s");
  ExpectStatus(Run({SetupRequest(MocapSetup()), GloveRequest(1.0, {})}),
               grpc::StatusCode::INVALID_ARGUMENT, "glove_sample.fingertips_m");
  ExpectHealthy();
}

TEST_F(DemonstrationErrorsTest, OtherMalformedMessages) {
  ExpectStatus(Run({SetupRequest(MarkerSetup()), SetupRequest(MarkerSetup())}),
               grpc::StatusCode::INVALID_ARGUMENT, "setup: sent twice");
  ExpectStatus(Run({SetupRequest(MarkerSetup()), FrameRequest(0.0, "not a png")}),
               grpc::StatusCode::INVALID_ARGUMENT, "frame.image.data");
  ExpectStatus(Run({SetupRequest(MocapSetup()), PosesRequest(0.0, "mug")}),
               grpc::StatusCode::INVALID_ARGUMENT, "object_poses.part_poses[0].part_name");
  ExpectStatus(
      Run({SetupRequest(MocapSetup()), PosesRequest(1.0, "cube"), PosesRequest(0.5, "cube")}),
      grpc::StatusCode::INVALID_ARGUMENT, "object_poses.timestamp_s");
  v1::DemonstrationSetup setup = MarkerSetup();
  setup.set_grasp_radius_m(0);
  ExpectStatus(Run({SetupRequest(setup)}), grpc::StatusCode::INVALID_ARGUMENT,
               "setup.grasp_radius_m");
  ExpectHealthy();
}

TEST_F(DemonstrationErrorsTest, ACancelledStreamLeavesTheServerHealthy) {
  auto stub = v1::DemonstrationService::NewStub(server_.channel());
  grpc::ClientContext context;
  auto stream = stub->AnalyzeDemonstration(&context);
  ASSERT_TRUE(stream->Write(SetupRequest(MocapSetup())));
  // Frames wait for a glove sample at or after their time, which never comes.
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(stream->Write(PosesRequest(k * 0.01, "cube")));
  context.TryCancel();
  v1::AnalyzeDemonstrationResponse response;
  while (stream->Read(&response)) {
  }
  EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::CANCELLED);
  EXPECT_TRUE(server_.server().pool().WaitIdle(std::chrono::seconds(5)));
  ExpectHealthy();
}

// A server of its own with tiny limits.
class DemonstrationLimitsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    limits_.max_mesh_bytes = 100;
    limits_.max_frame_bytes = 64;
    limits_.max_frames = 2;
    context_.reset(
        new ServiceContext{config_, pool_, scenes_, logger_, {}, {}, nullptr, nullptr, nullptr});
    service_ = std::make_unique<DemonstrationServiceImpl>(*context_, limits_);
    grpc::ServerBuilder builder;
    int port = 0;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
    builder.RegisterService(service_.get());
    server_ = builder.BuildAndStart();
    ASSERT_NE(port, 0);
    channel_ = grpc::CreateChannel("127.0.0.1:" + std::to_string(port),
                                   grpc::InsecureChannelCredentials());
  }
  void TearDown() override {
    server_->Shutdown();
    pool_.Shutdown();
  }
  v1::DemonstrationSetup SmallMeshSetup(v1::PoseSource source) {
    v1::DemonstrationSetup setup = MarkerSetup();
    setup.set_pose_source(source);
    setup.mutable_parts(0)->mutable_mesh()->set_data("v 0 0 0\nv 0.05 0 0\nv 0 0.05 0\nf 1 2 3\n");
    return setup;
  }

  ServerConfig config_ = TestConfig();
  PlanningWorkerPool pool_{1, 4};
  SceneStore scenes_{config_.scene_store};
  std::ostringstream log_;
  StructuredLogger logger_{LogFormat::kText, "info", &log_};
  DemonstrationLimits limits_;
  std::unique_ptr<ServiceContext> context_;
  std::unique_ptr<DemonstrationServiceImpl> service_;
  std::unique_ptr<grpc::Server> server_;
  std::shared_ptr<grpc::Channel> channel_;
};

TEST_F(DemonstrationLimitsTest, MeshFrameAndSessionLimitsAreResourceExhausted) {
  ExpectStatus(RunDemonstration(channel_, {SetupRequest(MarkerSetup())}),
               grpc::StatusCode::RESOURCE_EXHAUSTED, "setup.parts[0].mesh.data");
  ExpectStatus(RunDemonstration(channel_, {SetupRequest(SmallMeshSetup(v1::POSE_SOURCE_MARKERS)),
                                           FrameRequest(0.0, std::string(65, 'x'))}),
               grpc::StatusCode::RESOURCE_EXHAUSTED, "frame.image.data");
  const v1::DemonstrationSetup mocap = SmallMeshSetup(v1::POSE_SOURCE_MOCAP);
  ExpectStatus(RunDemonstration(channel_, {SetupRequest(mocap), PosesRequest(0, "cube"),
                                           PosesRequest(1, "cube"), PosesRequest(2, "cube")}),
               grpc::StatusCode::RESOURCE_EXHAUSTED, "object_poses: the session limit of 2");
  StreamOutcome ok = RunDemonstration(channel_, {SetupRequest(mocap), PosesRequest(0, "cube"),
                                                 GloveRequest(0, kTip), FinishRequest()});
  EXPECT_TRUE(ok.status.ok()) << ok.status.error_message();
}

TEST_F(DemonstrationLimitsTest, FrameDeclaringMorePixelsThanTheLimitIsRefusedBeforeDecoding) {
  // 33 bytes: a PNG signature and an IHDR declaring 8192 x 8192 (2^26) pixels, no data.
  std::string png("\x89PNG\r\n\x1a\n", 8);
  png.append(std::string("\0\0\0\x0d", 4)).append("IHDR");
  png.append(std::string("\0\0\x20\0\0\0\x20\0", 8));
  png.append(std::string("\x08\0\0\0\0", 5)).append(std::string(4, '\0'));
  ExpectStatus(RunDemonstration(channel_, {SetupRequest(SmallMeshSetup(v1::POSE_SOURCE_MARKERS)),
                                           FrameRequest(0.0, png)}),
               grpc::StatusCode::RESOURCE_EXHAUSTED, "limits.max_decoded_pixels");
}

}  // namespace
}  // namespace graspd::server::testing

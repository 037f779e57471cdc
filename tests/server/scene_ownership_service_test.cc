// Uploaded scenes belong to the client that uploaded them (its token's name,
// else its address) on a real loopback graspd with per-client tokens: another
// client planning on, deleting or re-uploading the name gets NOT_FOUND or its
// own scene, never the owner's; DeleteScene frees the owner's scene. Each
// client has its own connection (a connection is bound to its first token).
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "tests/server/security/security_test_support.h"
#include "tests/server/test_server.h"

namespace graspd::server::testing {
namespace {

// An ASCII PCD of `points` points (tiny: ownership does not need real scenes).
std::string SmallPcd(int points) {
  std::string pcd = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
                    std::to_string(points) + "\nHEIGHT 1\nPOINTS " + std::to_string(points) +
                    "\nDATA ascii\n";
  for (int i = 0; i < points; ++i) pcd.append(std::to_string(i)).append(" 0 1\n");
  return pcd;
}

// One connection per token, as separate clients have (a local subchannel pool,
// so that two channels to one address do not share a connection).
v1::GraspPlanningService::Stub& StubFor(TestServer& server, const std::string& token) {
  // By address: a channel to a port reused by a later server reconnects to that server.
  static std::map<std::pair<std::string, std::string>,
                  std::unique_ptr<v1::GraspPlanningService::Stub>>
      stubs;
  auto& stub = stubs[{server.address(), token}];
  if (!stub) {
    grpc::ChannelArguments args;
    args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
    stub = v1::GraspPlanningService::NewStub(
        grpc::CreateCustomChannel(server.address(), grpc::InsecureChannelCredentials(), args));
  }
  return *stub;
}

grpc::Status Upload(TestServer& server, const std::string& token, const std::string& name,
                    const std::string& bytes) {
  grpc::ClientContext context;
  SetShortDeadline(context);
  AddToken(context, token);
  v1::UploadSceneResponse response;
  auto writer = StubFor(server, token).UploadScene(&context, &response);
  v1::UploadSceneRequest message;
  message.mutable_header()->set_scene_name(name);
  message.mutable_header()->set_format(v1::CLOUD_FILE_FORMAT_PCD);
  message.mutable_header()->set_total_size_bytes(bytes.size());
  message.mutable_header()->set_frame_id("cam");
  if (writer->Write(message)) {
    message.set_chunk(bytes);
    writer->Write(message);
  }
  writer->WritesDone();
  return writer->Finish();
}

grpc::Status Plan(TestServer& server, const std::string& token, const std::string& name) {
  grpc::ClientContext context;
  SetShortDeadline(context);
  AddToken(context, token);
  v1::PlanGraspsRequest request;
  request.set_scene_name(name);
  v1::PlanGraspsResponse response;
  return StubFor(server, token).PlanGrasps(&context, request, &response);
}

grpc::Status Delete(TestServer& server, const std::string& token, const std::string& name,
                    v1::DeleteSceneResponse* response) {
  grpc::ClientContext context;
  SetShortDeadline(context);
  AddToken(context, token);
  v1::DeleteSceneRequest request;
  request.set_scene_name(name);
  return StubFor(server, token).DeleteScene(&context, request, response);
}

// 12 bytes per point plus the frame id, as the store counts a parsed cloud.
std::uint64_t Footprint(int points) { return 12u * static_cast<std::uint64_t>(points) + 3u; }

class SceneOwnershipServiceTest : public ::testing::Test {
 protected:
  static ServerConfig TokenConfig(const std::string& tokens_file) {
    ServerConfig config = TestConfig();
    config.auth.tokens_file = tokens_file;
    return config;
  }
  graspd::testing::TestCertificates certs_;
  TestServer server_{TokenConfig(WriteTokenFile(certs_))};
};

TEST_F(SceneOwnershipServiceTest, AnotherClientGetsNotFoundForPlanAndDelete) {
  ASSERT_TRUE(Upload(server_, kPlannerToken, "cell-a", SmallPcd(3)).ok());
  const grpc::Status plan = Plan(server_, kOperatorToken, "cell-a");
  EXPECT_EQ(plan.error_code(), grpc::StatusCode::NOT_FOUND) << plan.error_message();
  // The same answer as for a name nobody uploaded: the scene's existence is not revealed.
  EXPECT_EQ(plan.error_message(), "scene_name: no uploaded scene named 'cell-a'");
  v1::DeleteSceneResponse deleted;
  EXPECT_EQ(Delete(server_, kOperatorToken, "cell-a", &deleted).error_code(),
            grpc::StatusCode::NOT_FOUND);
  // Roles still decide who may delete at all: a bridge's token may not.
  EXPECT_EQ(Delete(server_, kBridgeToken, "cell-a", &deleted).error_code(),
            grpc::StatusCode::PERMISSION_DENIED);
  // The owner still has it.
  EXPECT_NE(Plan(server_, kPlannerToken, "cell-a").error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(server_.server().scenes().scene_count(), 1u);
}

TEST_F(SceneOwnershipServiceTest, UploadingTheSameNameDoesNotReplaceAnotherClientsScene) {
  ASSERT_TRUE(Upload(server_, kPlannerToken, "cell-a", SmallPcd(3)).ok());
  ASSERT_TRUE(Upload(server_, kOperatorToken, "cell-a", SmallPcd(5)).ok());
  EXPECT_EQ(server_.server().scenes().scene_count(), 2u);
  // Each deletes its own: the freed sizes tell the two scenes apart.
  v1::DeleteSceneResponse planner;
  const grpc::Status p = Delete(server_, kPlannerToken, "cell-a", &planner);
  ASSERT_TRUE(p.ok()) << p.error_message();
  EXPECT_EQ(planner.freed_bytes(), Footprint(3));
  v1::DeleteSceneResponse op;
  const grpc::Status o = Delete(server_, kOperatorToken, "cell-a", &op);
  ASSERT_TRUE(o.ok()) << o.error_message();
  EXPECT_EQ(op.freed_bytes(), Footprint(5));
  EXPECT_EQ(server_.server().scenes().scene_count(), 0u);
  EXPECT_EQ(server_.server().scenes().used_bytes(), 0);
  EXPECT_EQ(Plan(server_, kPlannerToken, "cell-a").error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST(SceneDeleteServiceTest, WithoutTokensThePeerAddressOwnsTheScene) {
  TestServer server;
  ASSERT_TRUE(Upload(server, "", "mine", SmallPcd(4)).ok());
  v1::DeleteSceneResponse deleted;
  const grpc::Status s = Delete(server, "", "mine", &deleted);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(deleted.freed_bytes(), Footprint(4));
  const grpc::Status again = Delete(server, "", "mine", &deleted);
  EXPECT_EQ(again.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(Delete(server, "", "", &deleted).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

}  // namespace
}  // namespace graspd::server::testing

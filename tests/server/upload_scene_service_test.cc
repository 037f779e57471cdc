// UploadScene over a real loopback server: complete uploads become plannable
// by name; anything incomplete or malformed leaves nothing behind.
#include <algorithm>

#include <gtest/gtest.h>

#include "tests/server/test_server.h"
#include "tests/support/test_data.h"

namespace graspd::server::testing {
namespace {

constexpr std::size_t kChunk = 1 << 20;

struct UploadOutcome {
  grpc::Status status;
  v1::UploadSceneResponse response;
};

// Sends `header` (unless null) and `bytes` in `chunk`-sized pieces, optionally
// stopping after `send_bytes`.
UploadOutcome Upload(v1::GraspPlanningService::Stub& stub, const v1::UploadSceneHeader* header,
                     const std::string& bytes, std::size_t chunk = kChunk,
                     std::size_t send_bytes = std::string::npos) {
  UploadOutcome out;
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
  auto writer = stub.UploadScene(&context, &out.response);
  v1::UploadSceneRequest message;
  bool open = true;
  if (header != nullptr) {
    *message.mutable_header() = *header;
    open = writer->Write(message);
  }
  const std::size_t end = std::min(bytes.size(), send_bytes);
  for (std::size_t at = 0; open && at < end; at += chunk) {
    message.set_chunk(bytes.substr(at, std::min(chunk, end - at)));
    open = writer->Write(message);
  }
  writer->WritesDone();
  out.status = writer->Finish();
  return out;
}

v1::UploadSceneHeader Header(const std::string& name, std::uint64_t size) {
  v1::UploadSceneHeader header;
  header.set_scene_name(name);
  header.set_format(v1::CLOUD_FILE_FORMAT_PCD);
  header.set_total_size_bytes(size);
  header.set_frame_id("camera");
  return header;
}

grpc::Status PlanOnScene(v1::GraspPlanningService::Stub& stub, const std::string& name,
                         v1::PlanGraspsResponse* response) {
  v1::PlanGraspsRequest request;
  request.set_scene_name(name);
  grpc::ClientContext context;
  return stub.PlanGrasps(&context, request, response);
}

class UploadSceneServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
    bytes_ = graspd::testing::ReadFileBytes(path_);
  }
  std::filesystem::path path_;
  std::string bytes_;
  TestServer server_;
};

TEST_F(UploadSceneServiceTest, UploadThenPlanByName) {
  GRASPD_REQUIRE_DATA(path_);
  ASSERT_GT(bytes_.size(), kChunk);  // several chunks
  const v1::UploadSceneHeader header = Header("table_mug", bytes_.size());
  UploadOutcome up = Upload(server_.stub(), &header, bytes_);
  ASSERT_TRUE(up.status.ok()) << up.status.error_message();
  EXPECT_EQ(up.response.scene_name(), "table_mug");
  EXPECT_EQ(up.response.size_bytes(), bytes_.size());
  EXPECT_EQ(up.response.num_points(), 104444u);

  v1::PlanGraspsResponse response;
  grpc::Status status = PlanOnScene(server_.stub(), "table_mug", &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(response.frame_id(), "camera");
  EXPECT_GE(response.objects_size(), 1);
  EXPECT_GE(response.grasps_size(), 1) << response.reason();
  EXPECT_TRUE(response.has_support_plane());
}

TEST_F(UploadSceneServiceTest, EmptyNameGetsAGeneratedOne) {
  GRASPD_REQUIRE_DATA(path_);
  const v1::UploadSceneHeader header = Header("", bytes_.size());
  UploadOutcome up = Upload(server_.stub(), &header, bytes_);
  ASSERT_TRUE(up.status.ok()) << up.status.error_message();
  EXPECT_EQ(up.response.scene_name().rfind("scene-", 0), 0u);
  v1::PlanGraspsResponse response;
  EXPECT_TRUE(PlanOnScene(server_.stub(), up.response.scene_name(), &response).ok());
}

TEST_F(UploadSceneServiceTest, TruncatedUploadLeavesNothingBehind) {
  GRASPD_REQUIRE_DATA(path_);
  const v1::UploadSceneHeader header = Header("truncated", bytes_.size());
  UploadOutcome up = Upload(server_.stub(), &header, bytes_, kChunk, bytes_.size() / 2);
  EXPECT_EQ(up.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(up.status.error_message().find("declared bytes"), std::string::npos)
      << up.status.error_message();
  v1::PlanGraspsResponse response;
  EXPECT_EQ(PlanOnScene(server_.stub(), "truncated", &response).error_code(),
            grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(server_.server().scenes().scene_count(), 0u);
  EXPECT_EQ(server_.server().scenes().used_bytes(), 0);  // the reservation is gone too
}

TEST_F(UploadSceneServiceTest, ChunkOverOneMebibyteIsRejected) {
  const std::string big(kChunk + 1, 'x');
  const v1::UploadSceneHeader header = Header("big_chunk", big.size());
  UploadOutcome up = Upload(server_.stub(), &header, big, big.size());
  EXPECT_EQ(up.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(up.status.error_message().rfind("chunk: 1048577 bytes exceed", 0), 0u)
      << up.status.error_message();
  EXPECT_EQ(server_.server().scenes().used_bytes(), 0);
}

TEST_F(UploadSceneServiceTest, HeaderMustComeFirst) {
  UploadOutcome up = Upload(server_.stub(), nullptr, "some bytes");
  EXPECT_EQ(up.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(up.status.error_message(), "header: must be the first message");
  UploadOutcome nothing = Upload(server_.stub(), nullptr, "");
  EXPECT_EQ(nothing.status.error_message(), "header: must be the first message");
}

TEST_F(UploadSceneServiceTest, BadHeadersAreRejected) {
  const v1::UploadSceneHeader bad_name = Header("no spaces/slashes", 10);
  EXPECT_EQ(Upload(server_.stub(), &bad_name, "0123456789").status.error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
  const v1::UploadSceneHeader zero = Header("zero", 0);
  UploadOutcome z = Upload(server_.stub(), &zero, "");
  EXPECT_EQ(z.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(z.status.error_message().rfind("header.total_size_bytes", 0), 0u);
  const v1::UploadSceneHeader huge = Header("huge", std::uint64_t{1} << 40);
  UploadOutcome h = Upload(server_.stub(), &huge, "");
  EXPECT_EQ(h.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_EQ(h.status.error_message().rfind("header.total_size_bytes", 0), 0u);
}

TEST_F(UploadSceneServiceTest, MoreBytesThanDeclaredAreRejected) {
  const v1::UploadSceneHeader header = Header("overflow", 10);
  UploadOutcome up = Upload(server_.stub(), &header, std::string(20, 'x'), 8);
  EXPECT_EQ(up.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(up.status.error_message().rfind("chunk: received 16 bytes", 0), 0u)
      << up.status.error_message();
}

TEST_F(UploadSceneServiceTest, CorruptPcdIsInvalidArgumentAndServerStaysHealthy) {
  GRASPD_REQUIRE_DATA(path_);
  // The header promises 104444 points; the body is torn off after a few lines.
  const std::string corrupt = bytes_.substr(0, 400);
  const v1::UploadSceneHeader header = Header("corrupt", corrupt.size());
  UploadOutcome up = Upload(server_.stub(), &header, corrupt);
  EXPECT_EQ(up.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT)
      << up.status.error_message();
  v1::PlanGraspsResponse response;
  EXPECT_EQ(PlanOnScene(server_.stub(), "corrupt", &response).error_code(),
            grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(CheckHealth(server_.channel(), ""), 1);
  EXPECT_EQ(server_.server().scenes().used_bytes(), 0);
}

TEST(UploadSceneLimitsTest, FullStoreRefusesInsteadOfEvicting) {
  const auto path = graspd::testing::DataPath("clouds/gpd/krylon.pcd");
  GRASPD_REQUIRE_DATA(path);
  const std::string bytes = graspd::testing::ReadFileBytes(path);
  ServerConfig config = TestConfig();
  config.scene_store.max_scenes = 1;
  TestServer server(config);
  const v1::UploadSceneHeader first = Header("first", bytes.size());
  ASSERT_TRUE(Upload(server.stub(), &first, bytes).status.ok());
  const v1::UploadSceneHeader second = Header("second", bytes.size());
  EXPECT_EQ(Upload(server.stub(), &second, bytes).status.error_code(),
            grpc::StatusCode::RESOURCE_EXHAUSTED);
  v1::PlanGraspsResponse response;
  EXPECT_NE(PlanOnScene(server.stub(), "first", &response).error_code(),
            grpc::StatusCode::NOT_FOUND);  // the old scene is still there
}

}  // namespace
}  // namespace graspd::server::testing

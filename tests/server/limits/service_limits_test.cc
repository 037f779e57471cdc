// limits.* on a real graspd over loopback: open sessions across clients,
// calls in flight per client (health exempt), idle sessions ended with what
// they held freed, and tickets released when calls end.
#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "tests/server/test_server.h"
#include "tests/support/test_data.h"
#include "tests/support/wait_for.h"

namespace graspd::server::testing {
namespace {

using graspd::testing::WaitFor;
using std::chrono::milliseconds;

ServerConfig LimitsConfig(int max_sessions, int max_in_flight, int idle_timeout_ms = 60'000) {
  ServerConfig config = TestConfig();
  config.limits.max_sessions = max_sessions;
  config.limits.max_in_flight_per_client = max_in_flight;
  config.limits.session_idle_timeout_ms = idle_timeout_ms;
  return config;
}

std::int64_t OpenSessions(const TestServer& server, const std::string& kind) {
  const AdmissionStats stats = const_cast<TestServer&>(server).server().admission().stats();
  auto it = stats.sessions_open.find(kind);
  return it == stats.sessions_open.end() ? 0 : it->second;
}

// An UploadScene stream whose header (declaring `declared` bytes) is sent.
class OpenUpload {
 public:
  OpenUpload(v1::GraspPlanningService::Stub& stub, const std::string& name,
             std::uint64_t declared) {
    writer_ = stub.UploadScene(&context_, &response_);
    v1::UploadSceneRequest header;
    header.mutable_header()->set_scene_name(name);
    header.mutable_header()->set_total_size_bytes(declared);
    writer_->Write(header);
  }
  bool Send(const std::string& chunk) {
    v1::UploadSceneRequest request;
    request.set_chunk(chunk);
    return writer_->Write(request);
  }
  grpc::Status Close() {
    writer_->WritesDone();
    return writer_->Finish();
  }

 private:
  grpc::ClientContext context_;
  v1::UploadSceneResponse response_;
  std::unique_ptr<grpc::ClientWriter<v1::UploadSceneRequest>> writer_;
};

grpc::Status Upload(v1::GraspPlanningService::Stub& stub, const std::string& name,
                    const std::string& bytes) {
  OpenUpload upload(stub, name, bytes.size());
  for (std::size_t at = 0; at < bytes.size(); at += 512 << 10) {
    if (!upload.Send(bytes.substr(at, 512 << 10))) break;
  }
  return upload.Close();
}

grpc::Status PlanEmpty(TestServer& server) {
  grpc::ClientContext context;
  v1::PlanGraspsResponse response;
  return server.stub().PlanGrasps(&context, v1::PlanGraspsRequest(), &response);
}

TEST(ServiceLimitsTest, OneSessionMoreThanMaxSessionsIsRefusedUntilOneEnds) {
  const auto path = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  TestServer server(LimitsConfig(/*max_sessions=*/1, /*max_in_flight=*/16));
  auto first = std::make_unique<OpenUpload>(server.stub(), "first", 1000);
  ASSERT_TRUE(WaitFor([&] { return OpenSessions(server, "UploadScene") == 1; }));

  OpenUpload second(server.stub(), "second", 1000);
  const grpc::Status refused = second.Close();
  EXPECT_EQ(refused.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_NE(refused.error_message().find("limits.max_sessions"), std::string::npos)
      << refused.error_message();
  // Every streaming kind shares the limit.
  grpc::ClientContext track_context;
  auto track = server.stub().TrackGrasp(&track_context);
  v1::TrackGraspResponse track_response;
  EXPECT_FALSE(track->Read(&track_response));
  EXPECT_EQ(track->Finish().error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);

  EXPECT_EQ(first->Close().error_code(), grpc::StatusCode::INVALID_ARGUMENT);  // truncated
  first.reset();
  EXPECT_TRUE(Upload(server.stub(), "after", graspd::testing::ReadFileBytes(path)).ok());
  EXPECT_EQ(server.server().admission().stats().rejected_max_sessions, 2u);
}

TEST(ServiceLimitsTest, CallsInFlightPerClientAreCappedButHealthIsExempt) {
  TestServer server(LimitsConfig(/*max_sessions=*/8, /*max_in_flight=*/1));
  auto upload = std::make_unique<OpenUpload>(server.stub(), "held", 1000);
  ASSERT_TRUE(WaitFor([&] { return OpenSessions(server, "UploadScene") == 1; }));

  const grpc::Status refused = PlanEmpty(server);
  EXPECT_EQ(refused.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_NE(refused.error_message().find("limits.max_in_flight_per_client"), std::string::npos)
      << refused.error_message();
  EXPECT_NE(refused.error_message().find("127.0.0.1"), std::string::npos);
  EXPECT_EQ(CheckHealth(server.channel(), ""), 1);

  upload->Close();
  upload.reset();
  // Admitted now: the empty request fails validation, not admission.
  EXPECT_EQ(PlanEmpty(server).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(PlanEmpty(server).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

TEST(ServiceLimitsTest, IdleUploadIsEndedAndItsPartialSceneFreed) {
  TestServer server(LimitsConfig(8, 16, /*idle_timeout_ms=*/200));
  OpenUpload upload(server.stub(), "idle", 1000);
  ASSERT_TRUE(upload.Send(std::string(100, 'x')));
  ASSERT_TRUE(WaitFor([&] { return server.server().scenes().used_bytes() == 1000; }));

  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(WaitFor([&] { return server.server().scenes().used_bytes() == 0; }));
  EXPECT_GE(std::chrono::steady_clock::now() - start, milliseconds(150));
  EXPECT_EQ(server.server().scenes().scene_count(), 0u);
  EXPECT_EQ(OpenSessions(server, "UploadScene"), 0);

  const grpc::Status status = upload.Close();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  EXPECT_NE(status.error_message().find("limits.session_idle_timeout_ms"), std::string::npos)
      << status.error_message();
  // The watchdog counts the session after ending it, so the client can see the end first.
  EXPECT_TRUE(WaitFor([&] { return server.server().admission().stats().ended_idle == 1u; }));
}

TEST(ServiceLimitsTest, IdleStrandSessionIsEnded) {
  TestServer server(LimitsConfig(8, 16, /*idle_timeout_ms=*/200));
  grpc::ClientContext context;
  auto stream = server.stub().TrackGrasp(&context);
  v1::TrackGraspResponse response;
  EXPECT_FALSE(stream->Read(&response));  // the server ends the silent stream
  const grpc::Status status = stream->Finish();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  EXPECT_NE(status.error_message().find("limits.session_idle_timeout_ms"), std::string::npos);
  EXPECT_TRUE(WaitFor([&] { return OpenSessions(server, "TrackGrasp") == 0; }));
}

TEST(ServiceLimitsTest, UploadThatKeepsSendingOutlivesTheIdleTimeout) {
  const auto path = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  const std::string bytes = graspd::testing::ReadFileBytes(path);
  TestServer server(LimitsConfig(8, 16, /*idle_timeout_ms=*/500));
  OpenUpload upload(server.stub(), "slow", bytes.size());
  const std::size_t step = bytes.size() / 10 + 1;
  for (std::size_t at = 0; at < bytes.size(); at += step) {  // ~1 s in all, 100 ms apart
    ASSERT_TRUE(upload.Send(bytes.substr(at, step)));
    std::this_thread::sleep_for(milliseconds(100));
  }
  EXPECT_TRUE(upload.Close().ok());
  EXPECT_EQ(server.server().admission().stats().ended_idle, 0u);
}

TEST(ServiceLimitsTest, MaxConcurrentStreamsHoldsBackStreamsOnOneConnection) {
  TestServer server(LimitsConfig(8, 16));
  ServerConfig one_stream = LimitsConfig(8, 16);
  one_stream.limits.max_concurrent_streams = 1;
  TestServer limited(one_stream);
  for (TestServer* s : {&server, &limited}) {
    grpc::ClientContext held_context;
    auto held = s->stub().TrackGrasp(&held_context);
    ASSERT_TRUE(WaitFor([&] { return OpenSessions(*s, "TrackGrasp") == 1; }));
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + milliseconds(500));
    v1::PlanGraspsResponse response;
    const grpc::StatusCode code =
        s->stub().PlanGrasps(&context, v1::PlanGraspsRequest(), &response).error_code();
    EXPECT_EQ(code, s == &limited ? grpc::StatusCode::DEADLINE_EXCEEDED
                                  : grpc::StatusCode::INVALID_ARGUMENT);
    held->WritesDone();
    held->Finish();
  }
}

}  // namespace
}  // namespace graspd::server::testing

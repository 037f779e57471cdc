// The server-wide byte budgets on a real graspd: limits.max_decoded_bytes_in_flight
// (bytes reserved before a scene is decoded, given back after) and
// capture.max_total_bytes_all_captures (what all open ReconstructCapture
// streams declared together). A request that does not fit is refused at once
// with RESOURCE_EXHAUSTED naming the key; the bytes come back when the holder ends.
#include <string>

#include <gtest/gtest.h>

#include "graspd/v1/capture_service.grpc.pb.h"
#include "tests/server/test_server.h"
#include "tests/support/wait_for.h"

namespace graspd::server::testing {
namespace {

using graspd::testing::WaitFor;

std::string SmallPcd(int points) {
  std::string pcd = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
                    std::to_string(points) + "\nHEIGHT 1\nPOINTS " + std::to_string(points) +
                    "\nDATA ascii\n";
  for (int i = 0; i < points; ++i) pcd.append(std::to_string(i % 10)).append(" 0 1\n");
  return pcd;
}

grpc::Status PlanOnFile(TestServer& server, const std::string& pcd) {
  v1::PlanGraspsRequest request;
  request.mutable_cloud_file()->set_data(pcd);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
  v1::PlanGraspsResponse response;
  return server.stub().PlanGrasps(&context, request, &response);
}

TEST(MemoryBudgetsServiceTest, DecodeThatDoesNotFitTheInFlightBudgetIsRefused) {
  ServerConfig config = TestConfig();
  config.limits.max_decoded_bytes_in_flight = 1000;  // less than 100 decoded points take
  TestServer server(config);
  const grpc::Status s = PlanOnFile(server, SmallPcd(100));
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
  EXPECT_EQ(s.error_message().rfind("limits.max_decoded_bytes_in_flight: ", 0), 0u)
      << s.error_message();
  EXPECT_EQ(server.server().decode_budget().used_bytes(), 0);
  // A scene that fits is decoded and planned; the budget is free again afterwards.
  const grpc::Status small = PlanOnFile(server, SmallPcd(20));
  EXPECT_NE(small.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << small.error_message();
  EXPECT_EQ(server.server().decode_budget().used_bytes(), 0);
}

// A cloud capture stream whose header (declaring `declared` PLY bytes) is sent.
class OpenCapture {
 public:
  OpenCapture(v1::CaptureService::Stub& stub, std::uint64_t declared) {
    context_.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    writer_ = stub.ReconstructCapture(&context_, &response_);
    v1::ReconstructCaptureRequest header;
    header.mutable_header()->set_cloud_size_bytes(declared);
    writer_->Write(header);
  }
  grpc::Status Finish(const std::string& chunk = "") {
    if (!chunk.empty()) {
      v1::ReconstructCaptureRequest message;
      message.set_chunk(chunk);
      writer_->Write(message);
    }
    writer_->WritesDone();
    return writer_->Finish();
  }

 private:
  grpc::ClientContext context_;
  v1::ReconstructCaptureResponse response_;
  std::unique_ptr<grpc::ClientWriter<v1::ReconstructCaptureRequest>> writer_;
};

TEST(MemoryBudgetsServiceTest, CaptureStreamsShareOneCapOverWhatTheyDeclared) {
  ServerConfig config = TestConfig();
  config.capture.max_total_bytes_all_captures = 1000;
  TestServer server(config);
  auto stub = v1::CaptureService::NewStub(server.channel());
  const ByteBudget& budget = server.server().capture_budget();
  OpenCapture first(*stub, 800);
  ASSERT_TRUE(WaitFor([&] { return budget.used_bytes() == 800; }));  // the header is held
  OpenCapture second(*stub, 800);
  const grpc::Status refused = second.Finish();
  EXPECT_EQ(refused.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << refused.error_message();
  EXPECT_EQ(refused.error_message().rfind("capture.max_total_bytes_all_captures: ", 0), 0u)
      << refused.error_message();
  EXPECT_EQ(budget.used_bytes(), 800);
  // The first stream ends (incomplete): its bytes come back and a new capture fits.
  EXPECT_EQ(first.Finish().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  ASSERT_TRUE(WaitFor([&] { return budget.used_bytes() == 0; }));
  OpenCapture third(*stub, 800);
  const grpc::Status parsed = third.Finish(std::string(800, 'p'));  // not a PLY
  EXPECT_EQ(parsed.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << parsed.error_message();
  ASSERT_TRUE(WaitFor([&] { return budget.used_bytes() == 0; }));
}

}  // namespace
}  // namespace graspd::server::testing

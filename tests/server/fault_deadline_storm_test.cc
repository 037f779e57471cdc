// A storm of calls with 1-5 ms deadlines from several threads: PlanGrasps on a
// real cloud, UploadScene of it and Health. Each ends OK or DEADLINE_EXCEEDED
// (RESOURCE_EXHAUSTED when the queue is full), never anything else; afterwards
// only the uploads that completed are in the store.
#include <atomic>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "tests/server/fault_checks.h"
#include "tests/support/test_data.h"

namespace graspd::server::testing {
namespace {

constexpr std::size_t kChunk = 1 << 20;

grpc::Status TinyUpload(v1::GraspPlanningService::Stub& stub, const std::string& name,
                        const std::string& bytes, std::chrono::milliseconds deadline) {
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + deadline);
  v1::UploadSceneResponse response;
  auto writer = stub.UploadScene(&context, &response);
  v1::UploadSceneRequest message;
  message.mutable_header()->set_scene_name(name);
  message.mutable_header()->set_format(v1::CLOUD_FILE_FORMAT_PCD);
  message.mutable_header()->set_total_size_bytes(bytes.size());
  bool open = writer->Write(message);
  for (std::size_t at = 0; open && at < bytes.size(); at += kChunk) {
    message.set_chunk(bytes.substr(at, std::min(kChunk, bytes.size() - at)));
    open = writer->Write(message);
  }
  writer->WritesDone();
  return writer->Finish();
}

TEST(FaultDeadlineStormTest, TinyDeadlinesEndOkOrDeadlineExceededAndFreeEverything) {
  GRASPD_REQUIRE_DATA(graspd::testing::DataPath("clouds/gpd/table_mug.pcd"));
  ServerConfig config = TestConfig();
  config.scene_store.max_scenes = 1000;
  config.scene_store.max_total_bytes = std::int64_t{8} << 30;
  TestServer server(config);
  const std::string& bytes = TableMugBytes();
  const v1::PlanGraspsRequest request = CloudFileRequest(bytes);
  constexpr int kThreads = 4, kCallsPerThread = 75;  // 300 calls
  std::mutex mu;
  std::multiset<grpc::StatusCode> seen;
  std::atomic<int> uploads_ok{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      auto stub = v1::GraspPlanningService::NewStub(FreshChannel(server));
      for (int i = 0; i < kCallsPerThread; ++i) {
        const std::chrono::milliseconds deadline(1 + (t + i) % 5);
        grpc::Status s;
        if (i % 3 == 0) {
          s = TinyUpload(*stub, "storm-" + std::to_string(t) + "-" + std::to_string(i), bytes,
                         deadline);
          if (s.ok()) ++uploads_ok;
        } else {
          grpc::ClientContext context;
          context.set_deadline(std::chrono::system_clock::now() + deadline);
          v1::PlanGraspsResponse response;
          s = stub->PlanGrasps(&context, request, &response);
        }
        std::lock_guard<std::mutex> lock(mu);
        seen.insert(s.error_code());
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(kThreads * kCallsPerThread));
  EXPECT_GT(seen.count(grpc::StatusCode::DEADLINE_EXCEEDED), 0u);
  ExpectOnlyCodes(seen, {grpc::StatusCode::OK, grpc::StatusCode::DEADLINE_EXCEEDED,
                         grpc::StatusCode::RESOURCE_EXHAUSTED});
  ExpectServerRecovered(server, std::nullopt);
  // Every upload the client saw complete is stored (one that completed as its
  // deadline struck may be too); nothing else holds store bytes: no partial
  // upload's reservation is left.
  const SceneStore& scenes = server.server().scenes();
  ASSERT_TRUE(TinyUpload(server.stub(), "storm-probe", bytes, std::chrono::seconds(60)).ok());
  const Result<std::shared_ptr<const PointCloud>> one = scenes.Find("127.0.0.1", "storm-probe");
  ASSERT_TRUE(one.ok());
  const std::int64_t footprint = SceneStore::FootprintBytes(**one);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (scenes.used_bytes() != static_cast<std::int64_t>(scenes.scene_count()) * footprint &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(scenes.used_bytes(), static_cast<std::int64_t>(scenes.scene_count()) * footprint);
  EXPECT_GE(scenes.scene_count(), static_cast<std::size_t>(uploads_ok.load()) + 1);
  EXPECT_LE(scenes.scene_count(), static_cast<std::size_t>(kThreads * kCallsPerThread / 3) + 1);
  ExpectEveryPlanEnded(server);
}

}  // namespace
}  // namespace graspd::server::testing

// Overload: many more concurrent PlanGrasps than workers + queue. Calls the
// pool cannot hold are refused at once with RESOURCE_EXHAUSTED; the rest are
// answered; nothing ends INTERNAL or UNKNOWN, and the server recovers.
#include <atomic>
#include <condition_variable>
#include <latch>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "tests/server/fault_checks.h"
#include "tests/support/test_data.h"

namespace graspd::server::testing {
namespace {

const std::set<grpc::StatusCode> kOverloadCodes = {grpc::StatusCode::OK,
                                                   grpc::StatusCode::RESOURCE_EXHAUSTED,
                                                   grpc::StatusCode::DEADLINE_EXCEEDED};

class FaultOverloadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    GRASPD_REQUIRE_DATA(graspd::testing::DataPath("clouds/gpd/table_mug.pcd"));
  }
};

// Workers held on a gate make the overload exact: 2 running, 4 queued, every
// other call refused while the gate is shut.
TEST_F(FaultOverloadTest, CallsBeyondWorkersAndQueueAreRefusedTheRestAnswered) {
  struct Gate {
    std::mutex mu;
    std::condition_variable cv;
    bool open = false;
  };
  auto gate = std::make_shared<Gate>();
  ServiceHooks hooks;
  hooks.before_plan = [gate] {
    std::unique_lock<std::mutex> lock(gate->mu);
    gate->cv.wait(lock, [&] { return gate->open; });
  };
  TestServer server(TestConfig(), hooks);  // 2 workers, queue 4
  const v1::PlanGraspsRequest request = CloudFileRequest(TableMugBytes());
  constexpr int kCalls = 20;
  std::mutex mu;
  std::multiset<grpc::StatusCode> seen;
  std::atomic<int> answered{0};
  std::vector<std::thread> calls;
  for (int i = 0; i < kCalls; ++i) {
    calls.emplace_back([&] {
      auto stub = v1::GraspPlanningService::NewStub(FreshChannel(server));
      grpc::ClientContext context;
      context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(300));
      v1::PlanGraspsResponse response;
      const grpc::Status s = stub->PlanGrasps(&context, request, &response);
      std::lock_guard<std::mutex> lock(mu);
      seen.insert(s.error_code());
      ++answered;
    });
  }
  const PlanningWorkerPool& pool = server.server().pool();
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (answered.load() < kCalls - 6 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(answered.load(), kCalls - 6);  // all but the 6 the pool holds
  EXPECT_EQ(pool.running(), 2u);
  EXPECT_EQ(pool.queued(), 4u);
  {
    std::lock_guard<std::mutex> lock(mu);
    EXPECT_EQ(seen.count(grpc::StatusCode::RESOURCE_EXHAUSTED),
              static_cast<std::size_t>(kCalls - 6));
  }
  {
    std::lock_guard<std::mutex> lock(gate->mu);
    gate->open = true;
  }
  gate->cv.notify_all();
  for (auto& t : calls) t.join();
  EXPECT_EQ(seen.count(grpc::StatusCode::OK), 6u);
  ExpectOnlyCodes(seen, kOverloadCodes);
  ExpectServerRecovered(server);
}

// Free-running: 24 clients released together, 3 calls each, against one
// worker and a queue of one, deadlines short enough that some queued calls
// expire. Only OK, RESOURCE_EXHAUSTED and DEADLINE_EXCEEDED, and the overload
// happened: with 24 calls arriving at once and room for two, the pool refuses
// calls (every call OK would need the clients to take turns). The per-client
// limit (limits.max_in_flight_per_client, 16, and every client here is
// 127.0.0.1) is raised so that the refusals counted are the pool's.
TEST_F(FaultOverloadTest, FreeRunningOverloadOnlyGivesOkExhaustedOrDeadline) {
  ServerConfig config = TestConfig();
  config.worker_threads = 1;
  config.queue_capacity = 1;
  config.limits.max_in_flight_per_client = 1000;
  TestServer server(config);
  const v1::PlanGraspsRequest request = CloudFileRequest(TableMugBytes());
  constexpr int kClients = 24, kCallsPerClient = 3;
  std::mutex mu;
  std::multiset<grpc::StatusCode> seen;
  int queue_full = 0;  // RESOURCE_EXHAUSTED from the planning pool
  std::latch start(kClients);
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c) {
    clients.emplace_back([&, c] {
      const std::shared_ptr<grpc::Channel> channel = FreshChannel(server);
      // Connected before the start, so that the first calls arrive together.
      channel->WaitForConnected(std::chrono::system_clock::now() + std::chrono::seconds(30));
      auto stub = v1::GraspPlanningService::NewStub(channel);
      start.arrive_and_wait();
      for (int i = 0; i < kCallsPerClient; ++i) {
        grpc::ClientContext context;
        context.set_deadline(std::chrono::system_clock::now() +
                             std::chrono::milliseconds(c % 2 == 0 ? 300 : 30'000));
        v1::PlanGraspsResponse response;
        const grpc::Status s = stub->PlanGrasps(&context, request, &response);
        std::lock_guard<std::mutex> lock(mu);
        seen.insert(s.error_code());
        if (s.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED &&
            s.error_message().find("planning queue full") != std::string::npos) {
          ++queue_full;
        }
      }
    });
  }
  for (auto& t : clients) t.join();
  ASSERT_EQ(seen.size(), static_cast<std::size_t>(kClients * kCallsPerClient));
  ASSERT_GT(queue_full, 0) << "the pool refused no call: " << seen.count(grpc::StatusCode::OK)
                           << " OK, " << seen.count(grpc::StatusCode::RESOURCE_EXHAUSTED)
                           << " RESOURCE_EXHAUSTED, "
                           << seen.count(grpc::StatusCode::DEADLINE_EXCEEDED)
                           << " DEADLINE_EXCEEDED";
  ExpectOnlyCodes(seen, kOverloadCodes);
  ExpectServerRecovered(server);
  ExpectEveryPlanEnded(server);
}

}  // namespace
}  // namespace graspd::server::testing

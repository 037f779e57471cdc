// Clients that cancel unary PlanGrasps calls in flight: while queued, while
// running, and at arbitrary moments. Every call ends CANCELLED (or OK when it
// won the race, but never all of them), every started plan ends, and the pool
// drains.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "tests/server/fault_checks.h"
#include "tests/support/test_data.h"
#include "tests/support/wait_for.h"

namespace graspd::server::testing {
namespace {

using graspd::testing::WaitFor;

// Holds plans on the worker (ServiceHooks::before_plan) until opened.
class Gate {
 public:
  void Pass() {
    std::unique_lock<std::mutex> lock(mu_);
    open_cv_.wait(lock, [this] { return open_; });
  }
  void Open() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      open_ = true;
    }
    open_cv_.notify_all();
  }

 private:
  std::mutex mu_;
  std::condition_variable open_cv_;
  bool open_ = false;
};

TEST(FaultCancelTest, CallsCancelledWhileRunningAndQueuedAllEnd) {
  GRASPD_REQUIRE_DATA(graspd::testing::DataPath("clouds/gpd/table_mug.pcd"));
  auto gate = std::make_shared<Gate>();
  ServiceHooks hooks;
  hooks.before_plan = [gate] { gate->Pass(); };
  TestServer server(TestConfig(), hooks);  // 2 workers, queue 4
  const v1::PlanGraspsRequest request = CloudFileRequest(TableMugBytes());
  constexpr int kCalls = 6;  // fills both workers and the queue
  std::vector<std::unique_ptr<grpc::ClientContext>> contexts;
  for (int i = 0; i < kCalls; ++i) {
    contexts.push_back(std::make_unique<grpc::ClientContext>());
    contexts.back()->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
  }
  std::vector<grpc::Status> statuses(kCalls);
  std::vector<std::thread> calls;
  for (int i = 0; i < kCalls; ++i) {
    calls.emplace_back([&, i] {
      v1::PlanGraspsResponse response;
      statuses[i] = server.stub().PlanGrasps(contexts[i].get(), request, &response);
    });
  }
  const PlanningWorkerPool& pool = server.server().pool();
  ASSERT_TRUE(
      WaitFor([&] { return pool.running() == 2 && pool.queued() == 4; }, std::chrono::seconds(60)));
  for (auto& c : contexts) c->TryCancel();
  gate->Open();
  for (auto& t : calls) t.join();
  for (const grpc::Status& s : statuses) {
    EXPECT_EQ(s.error_code(), grpc::StatusCode::CANCELLED) << s.error_message();
  }
  EXPECT_TRUE(pool.WaitIdle(std::chrono::seconds(60)));
  const ServiceCounters& counters = server.server().counters();
  EXPECT_EQ(counters.plans_succeeded.load(), 0u);
  EXPECT_GE(counters.plans_stopped.load(), 2u);  // the two held on the workers
  ExpectEveryPlanEnded(server);
  ExpectServerRecovered(server);
}

TEST(FaultCancelTest, CancelsAtArbitraryMomentsEndCancelledOrOk) {
  GRASPD_REQUIRE_DATA(graspd::testing::DataPath("clouds/gpd/table_mug.pcd"));
  ServerConfig config = TestConfig();
  config.queue_capacity = 64;  // only cancellation ends these calls early
  TestServer server(config);
  const v1::PlanGraspsRequest request = CloudFileRequest(TableMugBytes());
  std::mutex mu;
  std::multiset<grpc::StatusCode> seen;
  std::vector<std::thread> clients;
  for (int c = 0; c < 4; ++c) {
    clients.emplace_back([&, c] {
      for (int i = 0; i < 8; ++i) {
        grpc::ClientContext context;
        context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
        std::thread canceller([&context, delay = (c * 8 + i) % 11 * 7] {
          std::this_thread::sleep_for(std::chrono::milliseconds(delay));
          context.TryCancel();
        });
        v1::PlanGraspsResponse response;
        const grpc::Status s = server.stub().PlanGrasps(&context, request, &response);
        canceller.join();
        std::lock_guard<std::mutex> lock(mu);
        seen.insert(s.error_code());
      }
    });
  }
  for (auto& t : clients) t.join();
  ASSERT_EQ(seen.size(), 32u);
  // The fault happened: a cancel issued before the call starts (delay 0, three
  // of these 32; gRPC cancels the call as it starts) or while the call is
  // queued or planning (one plan of this 104k-point cloud takes tens of ms and
  // four clients share two workers) ends it CANCELLED. A run in which every
  // call won its race proves nothing about cancellation.
  ASSERT_GT(seen.count(grpc::StatusCode::CANCELLED), 0u)
      << "no call was cancelled: " << seen.count(grpc::StatusCode::OK) << " of 32 OK";
  ExpectOnlyCodes(seen, {grpc::StatusCode::OK, grpc::StatusCode::CANCELLED});
  ExpectServerRecovered(server);
  ExpectEveryPlanEnded(server);
}

}  // namespace
}  // namespace graspd::server::testing

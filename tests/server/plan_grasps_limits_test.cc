// Admission control and deadlines over a real loopback server: message-size
// limit, a full planning queue, and a deadline that stops the worker.
#include <atomic>
#include <future>
#include <thread>

#include <gtest/gtest.h>

#include "tests/server/test_server.h"
#include "tests/support/test_data.h"
#include "tests/support/wait_for.h"

namespace graspd::server::testing {
namespace {

using graspd::testing::WaitFor;
using namespace std::chrono_literals;

std::string TableMug() {
  return graspd::testing::ReadFileBytes(graspd::testing::DataPath("clouds/gpd/table_mug.pcd"));
}

TEST(PlanGraspsLimitsTest, MessageOverTheServerLimitIsResourceExhausted) {
  const auto path = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  ServerConfig config = TestConfig();
  config.max_message_bytes = 64 * 1024;
  TestServer server(config);
  v1::PlanGraspsRequest request = CloudFileRequest(TableMug());
  ASSERT_GT(request.ByteSizeLong(), 64u * 1024u);
  grpc::ClientContext context;
  v1::PlanGraspsResponse response;
  grpc::Status status = server.stub().PlanGrasps(&context, request, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << status.error_message();
  EXPECT_EQ(server.server().counters().plans_started.load(), 0u);
  EXPECT_EQ(CheckHealth(server.channel(), ""), 1);
}

// One worker held by the hook, one request waiting: the third is refused.
TEST(PlanGraspsLimitsTest, FullQueueIsResourceExhausted) {
  ServerConfig config = TestConfig();
  config.worker_threads = 1;
  config.queue_capacity = 1;
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<int> entered{0};
  ServiceHooks hooks;
  hooks.before_plan = [&] {
    ++entered;
    released.wait();
  };
  TestServer server(config, hooks);
  v1::PlanGraspsRequest request;
  request.mutable_cloud_file()->set_data("not a pcd");  // answered fast once released

  struct Call {
    grpc::ClientContext context;
    v1::PlanGraspsResponse response;
    std::promise<grpc::Status> done;
  };
  auto start = [&](Call& call) {
    server.stub().async()->PlanGrasps(&call.context, &request, &call.response,
                                      [&call](grpc::Status s) { call.done.set_value(s); });
  };
  Call running, waiting, refused;
  start(running);
  ASSERT_TRUE(WaitFor([&] { return entered.load() == 1; }));
  start(waiting);
  ASSERT_TRUE(WaitFor([&] { return server.server().pool().queued() == 1; }));
  start(refused);
  grpc::Status refused_status = refused.done.get_future().get();
  EXPECT_EQ(refused_status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_EQ(refused_status.error_message(), "planning queue full (capacity 1)");

  release.set_value();
  // The admitted calls were served (their scene is not a PCD: INVALID_ARGUMENT).
  EXPECT_EQ(running.done.get_future().get().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(waiting.done.get_future().get().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(entered.load(), 2);
}

// The hook holds the worker past the caller's deadline; the worker must then
// stop before its first stage instead of planning for nobody.
TEST(PlanGraspsLimitsTest, DeadlineExceededStopsTheWorker) {
  const auto path = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  ServiceHooks hooks;
  hooks.before_plan = [] { std::this_thread::sleep_for(1500ms); };
  TestServer server(TestConfig(), hooks);
  ASSERT_EQ(CheckHealth(server.channel(), ""), 1);  // connected: the deadline is all planning
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + 500ms);
  v1::PlanGraspsResponse response;
  grpc::Status status = server.stub().PlanGrasps(&context, CloudFileRequest(TableMug()), &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);

  const ServiceCounters& counters = server.server().counters();
  ASSERT_TRUE(WaitFor([&] { return counters.plans_stopped.load() == 1; }))
      << "started " << counters.plans_started.load() << ", log:\n"
      << server.log_text();
  EXPECT_TRUE(server.server().pool().WaitIdle(2s));
  EXPECT_EQ(counters.plans_started.load(), 1u);
  EXPECT_EQ(counters.stages_run.load(), 0u);  // not one stage ran after the deadline
  EXPECT_EQ(counters.plans_succeeded.load(), 0u);
}

// Without a hook: a tiny deadline on a real cloud. Whatever stage the
// deadline hits, the caller sees DEADLINE_EXCEEDED and the pool drains.
TEST(PlanGraspsLimitsTest, TinyDeadlineOnRealCloudLeavesThePoolIdle) {
  const auto path = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  TestServer server;
  const v1::PlanGraspsRequest request = CloudFileRequest(TableMug());
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + 1ms);
  v1::PlanGraspsResponse response;
  grpc::Status status = server.stub().PlanGrasps(&context, request, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  EXPECT_TRUE(server.server().pool().WaitIdle(5s));
  EXPECT_EQ(server.server().counters().plans_succeeded.load(), 0u);
}

TEST(PlanGraspsLimitsTest, CancelledCallStopsTheWorker) {
  const auto path = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  std::atomic<bool> entered{false};
  ServiceHooks hooks;
  hooks.before_plan = [&] {
    entered = true;
    std::this_thread::sleep_for(300ms);
  };
  TestServer server(TestConfig(), hooks);
  const v1::PlanGraspsRequest request = CloudFileRequest(TableMug());
  grpc::ClientContext context;
  v1::PlanGraspsResponse response;
  std::promise<grpc::Status> done;
  server.stub().async()->PlanGrasps(&context, &request, &response,
                                    [&](grpc::Status s) { done.set_value(s); });
  ASSERT_TRUE(WaitFor([&] { return entered.load(); }));
  context.TryCancel();
  EXPECT_EQ(done.get_future().get().error_code(), grpc::StatusCode::CANCELLED);
  const ServiceCounters& counters = server.server().counters();
  ASSERT_TRUE(WaitFor([&] { return counters.plans_stopped.load() == 1; }));
  EXPECT_EQ(counters.stages_run.load(), 0u);
  EXPECT_TRUE(server.server().pool().WaitIdle(2s));
}

}  // namespace
}  // namespace graspd::server::testing

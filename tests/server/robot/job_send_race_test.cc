// A bridge detached (timed out) while its job is being sent: the heartbeat
// thread ends the stream and fails the job's Pick while the planning worker
// sends the job. ServiceHooks::before_job_send holds the worker at exactly
// that point until the server has detached the silent bridge.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <thread>
#include <vector>

#include "tests/server/robot/fake_bridge_stream.h"
#include "tests/support/wait_for.h"

namespace graspd::server {
namespace {

using namespace std::chrono_literals;
using testing::Cell;
using testing::ExamplePick;
using testing::FakeBridgeStream;
using testing::FastHeartbeats;
using testing::TestServer;

// Bounded: true once ListRobots lists no robot (or the server stopped answering).
bool AwaitNoRobots(const std::shared_ptr<grpc::Channel>& channel) {
  auto stub = v1::RobotService::NewStub(channel);
  const auto until = std::chrono::steady_clock::now() + 20s;
  while (std::chrono::steady_clock::now() < until) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + 5s);
    v1::ListRobotsResponse list;
    if (!stub->ListRobots(&context, {}, &list).ok() || list.robots_size() == 0) return true;
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

TEST(JobSendRaceTest, ABridgeTimingOutWhileItsJobIsSentFailsThePickWithoutDeadlock) {
  std::atomic<TestServer*> server_ptr{nullptr};
  std::atomic<FakeBridgeStream*> bridge_ptr{nullptr};
  // 0 = the hook has not finished, 1 = the bridge was detached while the job
  // was being sent, 2 = it was not (the fault did not happen).
  std::atomic<int> detached_before_send{0};
  ServiceHooks hooks;
  hooks.before_job_send = [&] {
    // The bridge goes silent; the heartbeat thread detaches it and fails the
    // job while this worker is between registering the job and sending it.
    bridge_ptr.load()->Silence();
    detached_before_send = AwaitNoRobots(server_ptr.load()->channel()) ? 1 : 2;
  };
  TestServer server(FastHeartbeats(), hooks);
  server_ptr = &server;
  FakeBridgeStream bridge(server);
  bridge_ptr = &bridge;
  ASSERT_TRUE(bridge.Announce(Cell("cell-1")));
  v1::AttachResponse attached;
  ASSERT_TRUE(bridge.Read(&attached));

  std::vector<v1::PickResponse> seen;
  std::promise<grpc::Status> ended;
  std::thread client([&] {
    auto stub = v1::RobotService::NewStub(server.channel());
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + 60s);
    auto reader = stub->Pick(&context, ExamplePick("cell-1"));
    v1::PickResponse progress;
    while (reader->Read(&progress)) seen.push_back(progress);
    ended.set_value(reader->Finish());
  });
  std::future<grpc::Status> pick = ended.get_future();
  if (pick.wait_for(30s) != std::future_status::ready) {
    // The threads are deadlocked and cannot be joined: report and leave.
    std::fprintf(stderr,
                 "FAILED: the Pick did not end within 30 s: the heartbeat thread (closing the "
                 "silent bridge) and the planning worker (sending its job) deadlocked\n");
    std::fflush(stderr);
    std::_Exit(1);
  }
  client.join();
  // The Pick may end (failed by the detach) before the hook returns.
  ASSERT_TRUE(graspd::testing::WaitFor([&] { return detached_before_send.load() != 0; }, 30s));
  EXPECT_EQ(detached_before_send.load(), 1) << "the fault did not happen: the bridge stayed";
  const grpc::Status status = pick.get();
  ASSERT_TRUE(status.ok()) << status.error_message();
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back().stage(), v1::PICK_STAGE_FAILED);
  EXPECT_NE(seen.back().message().find("bridge detached"), std::string::npos)
      << seen.back().message();
  // The service still shuts down (its destructor joins the heartbeat thread).
}

}  // namespace
}  // namespace graspd::server

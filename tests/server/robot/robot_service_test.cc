// RobotService over a real loopback server, with the test playing the bridge
// on a real Attach stream (the real bridge against simulated controllers is
// tests/robot_bridge/bridge/pick_e2e_test.cc).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "tests/server/robot/fake_bridge_stream.h"

namespace graspd::server {
namespace {

using namespace std::chrono_literals;
using testing::Cell;
using testing::ExamplePick;
using testing::FakeBridgeStream;
using testing::FastHeartbeats;
using testing::Progress;
using testing::TestConfig;
using testing::TestServer;

TEST(RobotServiceTest, AttachNeedsAnAnnouncementFirst) {
  TestServer server;
  FakeBridgeStream bridge(server);
  ASSERT_TRUE(bridge.Heartbeat());
  const grpc::Status status = bridge.Finish();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("announce"), std::string::npos);
}

TEST(RobotServiceTest, AnnouncedCellIsListedAndTheNameIsUnique) {
  TestServer server;
  FakeBridgeStream bridge(server);
  ASSERT_TRUE(bridge.Announce(Cell("cell-1")));
  v1::AttachResponse attached;
  ASSERT_TRUE(bridge.Read(&attached));
  ASSERT_TRUE(attached.has_attached());
  EXPECT_EQ(attached.attached().robot_name(), "cell-1");
  EXPECT_GT(attached.attached().heartbeat_timeout_ms(), 0u);

  auto stub = v1::RobotService::NewStub(server.channel());
  grpc::ClientContext context;
  v1::ListRobotsResponse list;
  ASSERT_TRUE(stub->ListRobots(&context, {}, &list).ok());
  ASSERT_EQ(list.robots_size(), 1);
  EXPECT_EQ(list.robots(0).cell().arms(0).name(), "left");

  FakeBridgeStream second(server);
  ASSERT_TRUE(second.Announce(Cell("cell-1")));
  EXPECT_EQ(second.Finish().error_code(), grpc::StatusCode::ALREADY_EXISTS);

  FakeBridgeStream bad(server);
  v1::CellAnnouncement nan_base = Cell("cell-2");
  nan_base.mutable_arms(0)->mutable_base_pose()->mutable_position()->set_x(std::nan(""));
  ASSERT_TRUE(bad.Announce(nan_base));
  const grpc::Status status = bad.Finish();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(status.error_message().find("announce.arms[0].base_pose"), std::string::npos);
}

TEST(RobotServiceTest, PickRefusesUnknownRobotsAndBadRequests) {
  TestServer server;
  auto stub = v1::RobotService::NewStub(server.channel());
  auto pick_status = [&](const v1::PickRequest& request) {
    grpc::ClientContext context;
    auto reader = stub->Pick(&context, request);
    v1::PickResponse ignored;
    while (reader->Read(&ignored)) {
    }
    return reader->Finish();
  };
  EXPECT_EQ(pick_status(ExamplePick("nobody")).error_code(), grpc::StatusCode::NOT_FOUND);
  v1::PickRequest fast = ExamplePick("nobody");
  fast.set_speed_scale(1.5);
  const grpc::Status speed = pick_status(fast);
  EXPECT_EQ(speed.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(speed.error_message().find("speed_scale"), std::string::npos);
  v1::PickRequest nan_place = ExamplePick("nobody");
  nan_place.mutable_place_pose()->mutable_position()->set_z(std::nan(""));
  EXPECT_EQ(pick_status(nan_place).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

TEST(RobotServiceTest, PickPlansSendsTheJobAndStreamsTheBridgesProgress) {
  TestServer server;
  FakeBridgeStream bridge(server);
  ASSERT_TRUE(bridge.Announce(Cell("cell-1")));
  v1::AttachResponse attached;
  ASSERT_TRUE(bridge.Read(&attached));

  std::vector<v1::PickResponse> seen;
  grpc::Status pick_status;
  std::thread client([&] {
    auto stub = v1::RobotService::NewStub(server.channel());
    grpc::ClientContext context;
    auto reader = stub->Pick(&context, ExamplePick("cell-1"));
    v1::PickResponse progress;
    while (reader->Read(&progress)) seen.push_back(progress);
    pick_status = reader->Finish();
  });
  v1::AttachResponse job;
  ASSERT_TRUE(bridge.Read(&job));
  ASSERT_TRUE(job.has_job());
  ASSERT_GT(job.job().grasps_size(), 0);
  // Grasps arrive in the cell (table) frame: on the table, above its top.
  const v1::Grasp& best = job.job().grasps(0);
  EXPECT_EQ(best.frame_id(), "cell");
  EXPECT_GT(best.pose().position().z(), 0.0);
  EXPECT_LT(best.pose().position().z(), 0.3);
  EXPECT_LT(std::abs(best.pose().position().x()), 0.5);
  EXPECT_FALSE(job.job().has_place_pose());
  for (v1::PickStage stage : {v1::PICK_STAGE_ACCEPTED, v1::PICK_STAGE_MOVING,
                              v1::PICK_STAGE_GRASPED, v1::PICK_STAGE_LIFTED}) {
    ASSERT_TRUE(bridge.Send(Progress(job.job().job_id(), stage)));
  }
  client.join();
  ASSERT_TRUE(pick_status.ok()) << pick_status.error_message();
  ASSERT_EQ(seen.size(), 5u);
  EXPECT_EQ(seen.front().stage(), v1::PICK_STAGE_PLANNED);
  EXPECT_EQ(seen.back().stage(), v1::PICK_STAGE_LIFTED);  // lift-only job ends here
  EXPECT_EQ(seen.back().job_id(), job.job().job_id());
  EXPECT_EQ(bridge.Finish().error_code(), grpc::StatusCode::OK);
}

TEST(RobotServiceTest, ABridgeThatLeavesMidJobFailsThePick) {
  TestServer server;
  auto bridge = std::make_unique<FakeBridgeStream>(server);
  ASSERT_TRUE(bridge->Announce(Cell("cell-1")));
  v1::AttachResponse message;
  ASSERT_TRUE(bridge->Read(&message));
  std::vector<v1::PickResponse> seen;
  std::thread client([&] {
    auto stub = v1::RobotService::NewStub(server.channel());
    grpc::ClientContext context;
    auto reader = stub->Pick(&context, ExamplePick("cell-1"));
    v1::PickResponse progress;
    while (reader->Read(&progress)) seen.push_back(progress);
    EXPECT_TRUE(reader->Finish().ok());
  });
  ASSERT_TRUE(bridge->Read(&message));
  ASSERT_TRUE(message.has_job());
  ASSERT_TRUE(bridge->Send(Progress(message.job().job_id(), v1::PICK_STAGE_MOVING)));
  std::this_thread::sleep_for(50ms);
  bridge->Cancel();
  client.join();
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back().stage(), v1::PICK_STAGE_FAILED);
  EXPECT_NE(seen.back().message().find("bridge detached"), std::string::npos);
}

TEST(RobotServiceTest, ACancelledPickCancelsTheJobOnTheBridge) {
  TestServer server;
  FakeBridgeStream bridge(server);
  ASSERT_TRUE(bridge.Announce(Cell("cell-1")));
  v1::AttachResponse message;
  ASSERT_TRUE(bridge.Read(&message));
  grpc::ClientContext context;
  auto stub = v1::RobotService::NewStub(server.channel());
  auto reader = stub->Pick(&context, ExamplePick("cell-1"));
  ASSERT_TRUE(bridge.Read(&message));
  ASSERT_TRUE(message.has_job());
  const std::string job_id = message.job().job_id();
  context.TryCancel();
  ASSERT_TRUE(bridge.Read(&message));
  ASSERT_TRUE(message.has_cancel());
  EXPECT_EQ(message.cancel().job_id(), job_id);
  v1::PickResponse ignored;
  while (reader->Read(&ignored)) {
  }
  EXPECT_EQ(reader->Finish().error_code(), grpc::StatusCode::CANCELLED);
}

TEST(RobotServiceTest, EmergencyStopReachesTheBridgeAndASilentBridgeIsDetached) {
  TestServer server(FastHeartbeats());
  FakeBridgeStream bridge(server, /*heartbeats=*/false);
  ASSERT_TRUE(bridge.Announce(Cell("cell-1")));
  v1::AttachResponse message;
  ASSERT_TRUE(bridge.Read(&message));
  auto stub = v1::RobotService::NewStub(server.channel());
  v1::EmergencyStopResponse response;
  std::thread client([&] {
    grpc::ClientContext context;
    v1::EmergencyStopRequest request;
    request.set_robot("cell-1");
    request.set_reason("test");
    EXPECT_TRUE(stub->EmergencyStop(&context, request, &response).ok());
  });
  ASSERT_TRUE(bridge.Read(&message));
  ASSERT_TRUE(message.has_emergency_stop());
  EXPECT_EQ(message.emergency_stop().reason(), "test");
  ASSERT_TRUE(bridge.Acknowledge(message.emergency_stop()));
  client.join();
  EXPECT_TRUE(response.delivered()) << response.reason();
  // The bridge now says nothing: the server detaches it after the timeout.
  const grpc::Status status = bridge.AwaitEnd();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  grpc::ClientContext context;
  v1::ListRobotsResponse list;
  ASSERT_TRUE(stub->ListRobots(&context, {}, &list).ok());
  EXPECT_EQ(list.robots_size(), 0);
}

}  // namespace
}  // namespace graspd::server

#pragma once
// The test's side of RobotService for tests/server/robot/: a bridge's Attach
// stream driven by the test (FakeBridgeStream) and request builders, against a
// real loopback server (tests/server/test_server.h).

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/io/packed_cloud.h"
#include "core/scene/synthetic_tabletop_scene.h"
#include "graspd/v1/robot_service.grpc.pb.h"
#include "proto/convert/packed_cloud_conversion.h"
#include "proto/convert/pose_conversion.h"
#include "tests/server/test_server.h"

namespace graspd::server::testing {

using namespace std::chrono_literals;

inline ServerConfig FastHeartbeats() {
  ServerConfig config = TestConfig();
  config.robot.heartbeat_period_ms = 50;
  config.robot.heartbeat_timeout_ms = 400;
  return config;
}

inline v1::CellAnnouncement Cell(const std::string& name) {
  v1::CellAnnouncement cell;
  cell.set_robot_name(name);
  cell.set_frame_id("cell");
  v1::ArmInfo& arm = *cell.add_arms();
  arm.set_name("left");
  arm.set_model("ur5");
  arm.mutable_base_pose()->mutable_orientation()->set_w(1.0);
  arm.mutable_gripper()->set_type("onrobot_rg6");
  arm.mutable_gripper()->set_max_width_m(0.16);
  arm.mutable_gripper()->set_max_force_n(120);
  arm.mutable_gripper()->set_min_force_n(25);
  return cell;
}

// The bridge's end of Attach, driven by the test.
// Once announced it sends a heartbeat every 100 ms (as a bridge does) unless
// told to stay silent.
class FakeBridgeStream {
 public:
  explicit FakeBridgeStream(TestServer& server, bool heartbeats = true)
      : stub_(v1::RobotService::NewStub(server.channel())), heartbeats_(heartbeats) {
    context_.set_deadline(std::chrono::system_clock::now() + 30s);
    stream_ = stub_->Attach(&context_);
  }
  ~FakeBridgeStream() { StopHeartbeats(); }
  bool Announce(const v1::CellAnnouncement& cell) {
    v1::AttachRequest request;
    *request.mutable_announce() = cell;
    const bool ok = Write(request);
    if (ok && heartbeats_ && !beat_.joinable()) {
      beat_ = std::thread([this] {
        while (!stop_beating_.load()) {
          std::this_thread::sleep_for(100ms);
          if (!Heartbeat()) return;
        }
      });
    }
    return ok;
  }
  bool Send(const v1::JobProgress& progress) {
    v1::AttachRequest request;
    *request.mutable_progress() = progress;
    return Write(request);
  }
  bool Heartbeat() {
    v1::AttachRequest request;
    request.mutable_heartbeat()->set_sequence(1);
    return Write(request);
  }
  // The next message that is not a heartbeat.
  bool Read(v1::AttachResponse* response) {
    while (stream_->Read(response)) {
      if (!response->has_heartbeat()) return true;
    }
    return false;
  }
  // The bridge's acknowledgement of an EmergencyStopCommand.
  bool Acknowledge(const v1::EmergencyStopCommand& stop) {
    v1::AttachRequest request;
    request.mutable_emergency_stop_ack()->set_stop_id(stop.stop_id());
    return Write(request);
  }
  // Stops the heartbeats: the server will take the bridge for silent.
  void Silence() { StopHeartbeats(); }
  grpc::Status Finish() {
    StopHeartbeats();
    stream_->WritesDone();
    v1::AttachResponse ignored;
    while (stream_->Read(&ignored)) {
    }
    return stream_->Finish();
  }
  // Reads until the server ends the stream, sending nothing.
  grpc::Status AwaitEnd() {
    v1::AttachResponse ignored;
    while (stream_->Read(&ignored)) {
    }
    return stream_->Finish();
  }
  void Cancel() {
    StopHeartbeats();
    context_.TryCancel();
  }

 private:
  bool Write(const v1::AttachRequest& request) {
    std::lock_guard lock(write_mu_);
    return stream_->Write(request);
  }
  void StopHeartbeats() {
    stop_beating_ = true;
    if (beat_.joinable()) beat_.join();
  }

  std::unique_ptr<v1::RobotService::Stub> stub_;
  const bool heartbeats_;
  std::mutex write_mu_;
  std::atomic<bool> stop_beating_{false};
  std::thread beat_;
  grpc::ClientContext context_;
  std::unique_ptr<grpc::ClientReaderWriter<v1::AttachRequest, v1::AttachResponse>> stream_;
};

inline v1::PickRequest ExamplePick(const std::string& robot) {
  v1::PickRequest request;
  request.set_robot(robot);
  TabletopSceneConfig config;
  Result<SyntheticTabletopScene> scene = SyntheticTabletopScene::Create(config);
  EXPECT_TRUE(scene.ok());
  ToProto(PackCloud(scene->cloud()), *request.mutable_plan()->mutable_cloud());
  ToProtoPose(SceneCameraPose(config), *request.mutable_scene_pose());
  return request;
}

inline v1::JobProgress Progress(const std::string& job_id, v1::PickStage stage) {
  v1::JobProgress p;
  p.set_job_id(job_id);
  p.set_stage(stage);
  p.set_arm("left");
  return p;
}

}  // namespace graspd::server::testing

// BridgeSession's own races, forced with its test hooks (BridgeSessionHooks):
// a job arriving while the bridge stops, and graspd going silent while a write
// to it blocks. Also the emergency stop's acknowledgement to graspd. Real
// bridge, real UR and gripper simulators, graspd on loopback.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "tests/robot_bridge/bridge/cell_fixture.h"
#include "tests/support/wait_for.h"

namespace graspd::bridge::testing {
namespace {

using graspd::testing::WaitFor;
using namespace std::chrono_literals;

// A graspd that accepts Attach, answers Attached (heartbeat timeout 300 ms)
// and then goes silent: it sends nothing more and reads nothing.
class SilentGraspd final : public v1::RobotService::Service {
 public:
  SilentGraspd() {
    grpc::ServerBuilder builder;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port_);
    builder.RegisterService(this);
    server_ = builder.BuildAndStart();
  }
  ~SilentGraspd() override { server_->Shutdown(std::chrono::system_clock::now() + 1s); }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

  grpc::Status Attach(
      grpc::ServerContext* context,
      grpc::ServerReaderWriter<v1::AttachResponse, v1::AttachRequest>* stream) override {
    v1::AttachRequest announce;
    if (!stream->Read(&announce)) return grpc::Status::CANCELLED;
    v1::AttachResponse attached;
    attached.mutable_attached()->set_robot_name(announce.announce().robot_name());
    attached.mutable_attached()->set_heartbeat_timeout_ms(300);
    stream->Write(attached);
    while (!context->IsCancelled()) std::this_thread::sleep_for(10ms);
    return grpc::Status::CANCELLED;
  }

 private:
  int port_ = 0;
  std::unique_ptr<grpc::Server> server_;
};

std::string& SilentGraspdAddress() {
  static std::string address;
  return address;
}

// Writes block (as they do once graspd stops reading and the stream's flow
// control window is full) from Stall() until Release().
class WriteStall {
 public:
  void Stall() { stalled_ = true; }
  void Release() {
    {
      std::lock_guard lock(mu_);
      released_ = true;
    }
    wake_.notify_all();
  }
  int blocked() const { return blocked_.load(); }
  void BeforeWrite() {
    if (!stalled_.load()) return;
    ++blocked_;
    std::unique_lock lock(mu_);
    wake_.wait_for(lock, 60s, [this] { return released_; });  // bounded: never hangs the test
  }

 private:
  std::atomic<bool> stalled_{false};
  std::atomic<int> blocked_{0};
  std::mutex mu_;
  std::condition_variable wake_;
  bool released_ = false;
};

TEST(BridgeSessionTest, AJobArrivingAsTheBridgeStopsNeverStarts) {
  std::atomic<SimulatedCell*> cell_ptr{nullptr};
  std::atomic<int> stops_during_start{0};
  BridgeSessionHooks hooks;
  hooks.before_job_start = [&] {
    ++stops_during_start;
    cell_ptr.load()->bridge().Stop();
  };
  SimulatedCell cell(FacingArms(), nullptr, hooks);
  cell_ptr = &cell;
  ASSERT_TRUE(cell.WaitAttached());
  std::vector<v1::PickResponse> progress;
  (void)cell.Pick(&progress);  // fails: the bridge leaves
  cell.StopBridge();           // Run returned: the job thread, if any, is joined
  ASSERT_EQ(stops_during_start.load(), 1) << "the fault did not happen";
  const BridgeStatus status = cell.bridge().status();
  EXPECT_EQ(status.jobs_started, 0) << status.last_event;
  EXPECT_EQ(status.jobs_succeeded, 0);
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.back().stage(), v1::PICK_STAGE_FAILED);
}

TEST(BridgeSessionTest, GraspdGoingSilentIsNoticedWhileAWriteToItBlocks) {
  SilentGraspd graspd;
  SilentGraspdAddress() = graspd.address();
  WriteStall stall;
  BridgeSessionHooks hooks;
  hooks.before_write = [&] { stall.BeforeWrite(); };
  SimulatedCell cell(
      FacingArms(), [](CellConfig& c) { c.graspd_address = SilentGraspdAddress(); }, hooks);
  ASSERT_TRUE(WaitFor([&] { return cell.bridge().status().attached; }, 10s));
  stall.Stall();
  ASSERT_TRUE(WaitFor([&] { return stall.blocked() >= 1; }, 5s)) << "no write blocked";
  // graspd said nothing after Attached: past its 300 ms the bridge must notice.
  const bool noticed = WaitFor(
      [&] {
        return cell.bridge().status().last_event.find("graspd went silent") != std::string::npos;
      },
      10s);
  const std::string last_event = cell.bridge().status().last_event;
  stall.Release();
  EXPECT_TRUE(noticed) << "last event: " << last_event;
}

TEST(BridgeSessionTest, AnEmergencyStopIsAcknowledgedAndLatched) {
  SimulatedCell cell;
  ASSERT_TRUE(cell.WaitAttached());
  auto stub = v1::RobotService::NewStub(cell.server().channel());
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + 30s);
  v1::EmergencyStopRequest request;
  request.set_robot(cell.cell().robot_name);
  request.set_reason("operator");
  v1::EmergencyStopResponse response;
  const grpc::Status status = stub->EmergencyStop(&context, request, &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_TRUE(response.delivered()) << response.reason();
  // The ack follows the arms' stop: the latch is already set.
  EXPECT_TRUE(cell.bridge().status().emergency_stopped);
  // Latched: no job starts (graspd refuses it once the arm states say so, else the bridge).
  std::vector<v1::PickResponse> progress;
  const grpc::Status pick = cell.Pick(&progress);
  EXPECT_TRUE(!pick.ok() || (!progress.empty() && progress.back().stage() == v1::PICK_STAGE_FAILED))
      << pick.error_message();
  EXPECT_EQ(cell.bridge().status().jobs_started, 0);
}

// The simulated controllers start powered off. graspd must not list such an arm
// as READY when the cell leaves enabling it to a person (auto_enable: false); a
// cell that enables the chosen arm itself (the fixture's default) is ready.
std::vector<v1::ArmStatus> ListedStatuses(SimulatedCell& cell) {
  auto stub = v1::RobotService::NewStub(cell.server().channel());
  grpc::ClientContext context;
  v1::ListRobotsResponse list;
  std::vector<v1::ArmStatus> statuses;
  if (!stub->ListRobots(&context, {}, &list).ok() || list.robots_size() != 1) return statuses;
  for (const v1::ArmState& arm : list.robots(0).arms()) statuses.push_back(arm.status());
  return statuses;
}

TEST(BridgeSessionTest, APoweredOffArmIsListedNotEnabledUnlessTheCellEnablesIt) {
  SimulatedCell manual(FacingArms(), [](CellConfig& cell) {
    for (ArmCellConfig& arm : cell.arms) arm.auto_enable = false;
  });
  ASSERT_TRUE(manual.WaitAttached());
  std::vector<v1::ArmStatus> statuses;
  const std::vector<v1::ArmStatus> not_enabled(2, v1::ARM_STATUS_NOT_ENABLED);
  // The first arm states reach graspd a state period after the announce.
  (void)WaitFor([&] { return (statuses = ListedStatuses(manual)) == not_enabled; }, 10s);
  EXPECT_EQ(statuses, not_enabled);
  manual.StopBridge();

  SimulatedCell automatic;
  ASSERT_TRUE(automatic.WaitAttached());
  const std::vector<v1::ArmStatus> ready(2, v1::ARM_STATUS_READY);
  (void)WaitFor([&] { return (statuses = ListedStatuses(automatic)) == ready; }, 10s);
  EXPECT_EQ(statuses, ready);
}

}  // namespace
}  // namespace graspd::bridge::testing

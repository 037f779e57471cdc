#include "tests/robot_bridge/bridge/cell_fixture.h"

#include <chrono>

#include "core/common/check.h"

#include "core/io/packed_cloud.h"
#include "core/scene/synthetic_tabletop_scene.h"
#include "proto/convert/packed_cloud_conversion.h"
#include "proto/convert/pose_conversion.h"

namespace graspd::bridge::testing {
namespace {

using namespace std::chrono_literals;

Pose BaseAt(double x, double y, double yaw_rad) {
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(x, y, 0.0);
  X.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

}  // namespace

std::vector<SimArmSpec> FacingArms() {
  // At the home joints the UR5's tool points down ~0.49 m along the base's -x,
  // so each arm's hand starts above the table centre.
  return {{"left", BaseAt(-0.5, 0.0, M_PI)}, {"right", BaseAt(0.5, 0.0, 0.0)}};
}

SimulatedCell::SimulatedCell(std::vector<SimArmSpec> arms, void (*tune)(CellConfig&),
                             BridgeSessionHooks hooks) {
  server::ServerConfig config = server::testing::TestConfig();
  config.robot.heartbeat_period_ms = 50;
  config.robot.heartbeat_timeout_ms = 500;
  server_ = std::make_unique<server::testing::TestServer>(config);

  cell_.robot_name = "cell-1";
  cell_.graspd_address = server_->address();
  cell_.heartbeat_period_ms = 50;
  cell_.reconnect_backoff_ms = 100;
  cell_.state_period_ms = 50;
  std::vector<std::unique_ptr<BridgeArm>> bridge_arms;
  for (const SimArmSpec& spec : arms) {
    ur::UrControllerSimConfig sim;
    sim.rtde_port = sim.primary_port = sim.secondary_port = sim.dashboard_port = 0;
    sim.arm.initial_q = spec.initial_q;
    auto ur = ur::UrControllerSim::Start(sim);
    GRASPD_CHECK_MSG(ur.ok(), "cannot start the UR simulator");
    OnRobotRgSimConfig rg;
    rg.port = 0;
    rg.object_width_m = spec.object_width_m;
    auto gripper = OnRobotRgSim::Start(rg);
    GRASPD_CHECK_MSG(gripper.ok(), "cannot start the gripper simulator");

    ArmCellConfig arm;
    arm.name = spec.name;
    arm.X_WBase = spec.X_WBase;
    arm.rtde_port = (*ur)->rtde_port();
    arm.dashboard_port = (*ur)->dashboard_port();
    arm.script_port = (*ur)->secondary_port();
    arm.reverse_port = arm.trajectory_port = arm.script_command_port = 0;
    // Generous: a loaded CI machine can stall a thread for ~100 ms.
    arm.watchdog_ms = 500;
    arm.gripper_port = (*gripper)->port();
    arm.workspace_W = {{-1.5, -1.0, -0.05}, {1.5, 1.0, 1.0}};
    arm.max_joint_speed_rad_s = 3.0;
    arm.max_joint_accel_rad_s2 = 30.0;
    arm.max_tool_speed_m_s = 2.0;
    arm.home_q = spec.initial_q;
    // The simulated controllers start powered off, as a real one does after a
    // boot; this bench cell lets the bridge power the chosen arm on (a real
    // cell leaves that to a person at the pendant: auto_enable: false).
    arm.auto_enable = true;
    cell_.arms.push_back(arm);
    ur_.push_back(std::move(ur).value());
    rg_.push_back(std::move(gripper).value());
  }
  if (tune != nullptr) tune(cell_);
  for (const ArmCellConfig& arm : cell_.arms) {
    auto bridge_arm = MakeUrBridgeArm(arm, cell_);
    GRASPD_CHECK_MSG(bridge_arm.ok(), "cannot make the bridge arm");
    bridge_arms.push_back(std::move(bridge_arm).value());
  }
  bridge_ = std::make_unique<BridgeSession>(cell_, std::move(bridge_arms), GraspdLink{},
                                            std::move(hooks));
  bridge_thread_ = std::thread([this] { bridge_->Run(); });
}

SimulatedCell::~SimulatedCell() {
  StopBridge();
  bridge_.reset();
  server_.reset();
}

void SimulatedCell::StopBridge() {
  bridge_->Stop();
  if (bridge_thread_.joinable()) bridge_thread_.join();
}

bool SimulatedCell::WaitAttached() {
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (std::chrono::steady_clock::now() < until) {
    if (server_ != nullptr) {
      auto stub = v1::RobotService::NewStub(server_->channel());
      grpc::ClientContext context;
      v1::ListRobotsResponse list;
      if (stub->ListRobots(&context, {}, &list).ok() && list.robots_size() == 1) return true;
    }
    std::this_thread::sleep_for(20ms);
  }
  return false;
}

grpc::Status SimulatedCell::Pick(std::vector<v1::PickResponse>* progress, double speed_scale,
                                 const std::optional<Pose>& place_W) {
  v1::PickRequest request;
  request.set_robot(cell_.robot_name);
  TabletopSceneConfig scene_config;
  Result<SyntheticTabletopScene> scene = SyntheticTabletopScene::Create(scene_config);
  GRASPD_CHECK(scene.ok());
  ToProto(PackCloud(scene->cloud()), *request.mutable_plan()->mutable_cloud());
  ToProtoPose(SceneCameraPose(scene_config), *request.mutable_scene_pose());
  request.set_speed_scale(speed_scale);
  if (place_W) ToProtoPose(*place_W, *request.mutable_place_pose());
  auto stub = v1::RobotService::NewStub(server_->channel());
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + 60s);
  auto reader = stub->Pick(&context, request);
  v1::PickResponse message;
  while (reader->Read(&message)) progress->push_back(message);
  return reader->Finish();
}

}  // namespace graspd::bridge::testing

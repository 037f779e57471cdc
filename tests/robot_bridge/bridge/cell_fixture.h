#pragma once
// A whole robot cell on loopback for end-to-end tests: a real graspd
// (TestServer), one simulated UR controller and one simulated OnRobot RG6 per
// arm (every port ephemeral), and graspd-bridge's BridgeSession running on its
// own thread against them. The cell frame is the synthetic tabletop's table
// frame (z up, table top at z = 0). A simulator that cannot start is a broken
// test machine: GRASPD_CHECK aborts. Used by tests and bench/robot_bench.

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "graspd/v1/robot_service.grpc.pb.h"
#include "robot_bridge/bridge/bridge_session.h"
#include "robot_bridge/bridge/cell/cell_config.h"
#include "robot_bridge/sim/controller/ur_controller_sim.h"
#include "robot_bridge/sim/grippers/onrobot_rg_sim.h"
#include "tests/server/test_server.h"

namespace graspd::bridge::testing {

struct SimArmSpec {
  std::string name;
  Pose X_WBase = Pose::Identity();
  JointVector initial_q{0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0};
  double object_width_m = 0.05;  // what the gripper finds between its fingers
};

// Two arms facing each other across the table (left at x = -0.5 turned to face
// +x, right at x = +0.5).
std::vector<SimArmSpec> FacingArms();

class SimulatedCell {
 public:
  explicit SimulatedCell(std::vector<SimArmSpec> arms = FacingArms(),
                         void (*tune)(CellConfig&) = nullptr, BridgeSessionHooks hooks = {});
  ~SimulatedCell();

  // Blocks until graspd lists the robot (true) or 10 s pass.
  bool WaitAttached();
  // Pick on the synthetic tabletop; collects every progress message.
  grpc::Status Pick(std::vector<v1::PickResponse>* progress, double speed_scale = 1.0,
                    const std::optional<Pose>& place_W = std::nullopt);
  // Stops graspd (the bridge keeps running and retries).
  void StopServer() { server_.reset(); }
  // Stops the bridge and waits until its Run returned (its job thread joined).
  void StopBridge();

  server::testing::TestServer& server() { return *server_; }
  ur::UrControllerSim& ur(std::size_t i) { return *ur_[i]; }
  OnRobotRgSim& gripper(std::size_t i) { return *rg_[i]; }
  BridgeSession& bridge() { return *bridge_; }
  const CellConfig& cell() const { return cell_; }

 private:
  std::unique_ptr<server::testing::TestServer> server_;
  std::vector<std::unique_ptr<ur::UrControllerSim>> ur_;
  std::vector<std::unique_ptr<OnRobotRgSim>> rg_;
  CellConfig cell_;
  std::unique_ptr<BridgeSession> bridge_;
  std::thread bridge_thread_;
};

}  // namespace graspd::bridge::testing

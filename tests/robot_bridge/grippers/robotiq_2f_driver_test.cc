// The Robotiq 2F driver against the simulated URCap socket over loopback.
#include "robot_bridge/grippers/robotiq_2f_driver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <future>
#include <thread>

#include "robot_bridge/grippers/gripper_factory.h"
#include "robot_bridge/net/tcp_socket.h"
#include "robot_bridge/sim/grippers/robotiq_2f_sim.h"

namespace graspd {
namespace {

using std::chrono::milliseconds;

constexpr double kWidthTolerance = 0.0004;  // one position byte is 0.33 mm on the 2F-85
constexpr milliseconds kMoveTimeout{10000};

std::unique_ptr<Robotiq2fSim> StartSim(double object_width_m, double speed_m_s = 0.5) {
  Robotiq2fSimConfig config;
  config.port = 0;
  config.finger_speed_m_s = speed_m_s;
  config.object_width_m = object_width_m;
  config.activation_time_s = 0.05;
  auto sim = Robotiq2fSim::Start(config);
  EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.error().ToString());
  return std::move(sim).value();
}

std::unique_ptr<GripperDriver> MakeDriver(std::uint16_t port) {
  GripperDriverConfig config;
  config.type = "robotiq_2f85";
  config.port = port;
  auto driver = MakeGripperDriver(config);
  EXPECT_TRUE(driver.ok());
  return std::move(driver).value();
}

// Asks the simulator directly, as a second client would.
std::string Ask(std::uint16_t port, const std::string& request) {
  auto stream = net::TcpStream::Connect("127.0.0.1", port, milliseconds(1000));
  if (!stream.ok() || stream->WriteAll(request + "\n")) return "<no connection>";
  Result<std::string> line = stream->ReadLine(milliseconds(1000));
  return line.ok() ? *line : line.error().message;
}

TEST(Robotiq2fDriverTest, ConnectActivatesTheGripper) {
  auto sim = StartSim(0.0);
  EXPECT_EQ(Ask(sim->port(), "GET STA"), "STA 0");
  auto driver = MakeDriver(sim->port());
  MaybeError connect = driver->Connect(milliseconds(3000));
  ASSERT_FALSE(connect) << connect->ToString();
  EXPECT_EQ(Ask(sim->port(), "GET STA"), "STA 3");
  EXPECT_EQ(Ask(sim->port(), "GET ACT"), "ACT 1");
}

TEST(Robotiq2fDriverTest, ClosingOnAnObjectStopsThereWithObj2) {
  auto sim = StartSim(0.05);
  auto driver = MakeDriver(sim->port());
  Result<GripperStatus> status = driver->MoveTo(0.0, 100.0, kMoveTimeout);
  ASSERT_TRUE(status.ok()) << status.error().ToString();
  EXPECT_TRUE(status->grip_detected);
  EXPECT_NEAR(status->width_m, 0.05, kWidthTolerance);
  EXPECT_EQ(Ask(sim->port(), "GET OBJ"), "OBJ 2");
  EXPECT_EQ(Ask(sim->port(), "GET PRE"), "PRE 255");
}

TEST(Robotiq2fDriverTest, ClosingOnNothingReachesThePositionWithObj3ThenOpens) {
  auto sim = StartSim(0.0);
  auto driver = MakeDriver(sim->port());
  Result<GripperStatus> closed = driver->MoveTo(0.02, 50.0, kMoveTimeout);
  ASSERT_TRUE(closed.ok()) << closed.error().ToString();
  EXPECT_FALSE(closed->grip_detected);
  EXPECT_NEAR(closed->width_m, 0.02, kWidthTolerance);
  EXPECT_EQ(Ask(sim->port(), "GET OBJ"), "OBJ 3");
  Result<GripperStatus> opened = driver->MoveTo(0.085, 50.0, kMoveTimeout);
  ASSERT_TRUE(opened.ok());
  EXPECT_NEAR(opened->width_m, 0.085, 1e-9);
  EXPECT_NEAR(sim->width_m(), 0.085, 1e-9);
}

TEST(Robotiq2fDriverTest, OutOfRangeWidthOrForceIsRefusedBeforeAnyByteIsSent) {
  auto sim = StartSim(0.0);
  auto driver = MakeDriver(sim->port());
  EXPECT_EQ(driver->MoveTo(0.09, 100.0, kMoveTimeout).error().field, "width_m");
  EXPECT_EQ(sim->connections_accepted(), 0u);
  ASSERT_FALSE(driver->Connect(milliseconds(3000)));
  const std::size_t requests = sim->request_count();
  EXPECT_EQ(driver->MoveTo(-0.01, 100.0, kMoveTimeout).error().field, "width_m");
  EXPECT_EQ(driver->MoveTo(0.04, 10.0, kMoveTimeout).error().field, "force_n");  // 20 N min
  EXPECT_EQ(driver->MoveTo(0.04, std::nan(""), kMoveTimeout).error().field, "force_n");
  EXPECT_EQ(driver->MoveTo(0.04, 236.0, kMoveTimeout).error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(sim->request_count(), requests);
}

TEST(Robotiq2fDriverTest, DroppedConnectionMidMoveFailsCleanlyThenReconnects) {
  auto sim = StartSim(0.0, 0.01);  // 85 mm takes 8.5 s
  auto driver = MakeDriver(sim->port());
  ASSERT_FALSE(driver->Connect(milliseconds(3000)));
  auto move = std::async(std::launch::async,
                         [&] { return driver->MoveTo(0.0, 100.0, milliseconds(20000)); });
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (sim->width_m() > 0.084 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(milliseconds(5));
  }
  ASSERT_LE(sim->width_m(), 0.084);
  sim->DropConnections();
  Result<GripperStatus> interrupted = move.get();
  ASSERT_FALSE(interrupted.ok());
  EXPECT_EQ(interrupted.error().code, ErrorCode::kFailedPrecondition);
  EXPECT_NE(interrupted.error().message.find("connection closed"), std::string::npos)
      << interrupted.error().message;

  Result<GripperStatus> after = driver->ReadStatus();  // reconnects; still active
  ASSERT_TRUE(after.ok()) << after.error().ToString();
  EXPECT_TRUE(after->busy);
  EXPECT_EQ(sim->connections_accepted(), 2u);
}

TEST(Robotiq2fDriverTest, StillMovingAtTheTimeoutIsDeadlineExceededAndStopHolds) {
  auto sim = StartSim(0.0, 0.01);
  auto driver = MakeDriver(sim->port());
  Result<GripperStatus> move = driver->MoveTo(0.0, 100.0, milliseconds(200));
  ASSERT_FALSE(move.ok());
  EXPECT_EQ(move.error().code, ErrorCode::kDeadlineExceeded);
  ASSERT_FALSE(driver->Stop());
  EXPECT_EQ(Ask(sim->port(), "GET GTO"), "GTO 0");
  const double held = sim->width_m();
  EXPECT_LT(held, 0.085);
  std::this_thread::sleep_for(milliseconds(100));
  EXPECT_DOUBLE_EQ(sim->width_m(), held);
}

}  // namespace
}  // namespace graspd

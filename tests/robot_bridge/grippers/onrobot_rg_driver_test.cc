// The OnRobot RG driver against the simulated Compute Box over loopback.
#include "robot_bridge/grippers/onrobot_rg_driver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <future>
#include <thread>

#include "robot_bridge/grippers/gripper_factory.h"
#include "robot_bridge/net/tcp_socket.h"
#include "robot_bridge/sim/grippers/onrobot_rg_sim.h"

namespace graspd {
namespace {

using std::chrono::milliseconds;

constexpr double kWidthTolerance = 0.0002;  // the wire unit is 0.1 mm
constexpr milliseconds kMoveTimeout{10000};

std::unique_ptr<OnRobotRgSim> StartSim(double object_width_m, double speed_m_s = 0.5) {
  OnRobotRgSimConfig config;
  config.port = 0;
  config.model = "rg6";
  config.finger_speed_m_s = speed_m_s;
  config.object_width_m = object_width_m;
  auto sim = OnRobotRgSim::Start(config);
  EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.error().ToString());
  return std::move(sim).value();
}

std::unique_ptr<GripperDriver> MakeDriver(std::uint16_t port, int unit = 65) {
  GripperDriverConfig config;
  config.type = "onrobot_rg6";
  config.port = port;
  config.modbus_unit = unit;
  auto driver = MakeGripperDriver(config);
  EXPECT_TRUE(driver.ok());
  return std::move(driver).value();
}

TEST(OnRobotRgDriverTest, ClosingOnA50mmObjectStopsThereWithGripDetected) {
  auto sim = StartSim(0.05);
  auto driver = MakeDriver(sim->port());
  ASSERT_FALSE(driver->Connect(milliseconds(2000)));
  Result<GripperStatus> status = driver->MoveTo(0.0, 40.0, kMoveTimeout);
  ASSERT_TRUE(status.ok()) << status.error().ToString();
  EXPECT_NEAR(status->width_m, 0.05, kWidthTolerance);
  EXPECT_TRUE(status->grip_detected);
  EXPECT_FALSE(status->busy);
  EXPECT_NEAR(sim->width_m(), 0.05, 1e-9);
}

TEST(OnRobotRgDriverTest, ClosingOnNothingReachesTheTargetAndOpeningReleases) {
  auto sim = StartSim(0.0);
  auto driver = MakeDriver(sim->port());
  Result<GripperStatus> closed = driver->MoveTo(0.03, 40.0, kMoveTimeout);  // connects itself
  ASSERT_TRUE(closed.ok()) << closed.error().ToString();
  EXPECT_NEAR(closed->width_m, 0.03, kWidthTolerance);
  EXPECT_FALSE(closed->grip_detected);

  sim->SetObjectWidth(0.02);  // an object between the fingers (30 mm apart)
  Result<GripperStatus> gripped = driver->MoveTo(0.0, 40.0, kMoveTimeout);
  ASSERT_TRUE(gripped.ok());
  EXPECT_TRUE(gripped->grip_detected);
  Result<GripperStatus> opened = driver->MoveTo(0.16, 40.0, kMoveTimeout);
  ASSERT_TRUE(opened.ok());
  EXPECT_NEAR(opened->width_m, 0.16, kWidthTolerance);
  EXPECT_FALSE(opened->grip_detected);
  Result<GripperStatus> read = driver->ReadStatus();
  ASSERT_TRUE(read.ok());
  EXPECT_NEAR(read->width_m, 0.16, kWidthTolerance);
}

TEST(OnRobotRgDriverTest, OutOfRangeWidthOrForceIsRefusedBeforeAnyByteIsSent) {
  auto sim = StartSim(0.0);
  auto driver = MakeDriver(sim->port());
  // Not connected yet: a refused command must not even connect.
  Result<GripperStatus> too_wide = driver->MoveTo(0.17, 40.0, kMoveTimeout);
  ASSERT_FALSE(too_wide.ok());
  EXPECT_EQ(too_wide.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(too_wide.error().field, "width_m");
  EXPECT_EQ(sim->connections_accepted(), 0u);

  ASSERT_FALSE(driver->Connect(milliseconds(2000)));
  const std::size_t requests = sim->request_count();
  EXPECT_EQ(driver->MoveTo(-0.001, 40.0, kMoveTimeout).error().field, "width_m");
  EXPECT_EQ(driver->MoveTo(std::nan(""), 40.0, kMoveTimeout).error().field, "width_m");
  EXPECT_EQ(driver->MoveTo(0.05, 20.0, kMoveTimeout).error().field, "force_n");  // RG6: 25 N min
  EXPECT_EQ(driver->MoveTo(0.05, 121.0, kMoveTimeout).error().field, "force_n");
  EXPECT_EQ(sim->request_count(), requests);
  EXPECT_NEAR(sim->width_m(), 0.16, 1e-9);
}

TEST(OnRobotRgDriverTest, AnotherUnitIsNotServed) {
  auto sim = StartSim(0.0);
  auto driver = MakeDriver(sim->port(), 66);
  MaybeError connect = driver->Connect(milliseconds(2000));
  ASSERT_TRUE(connect);
  EXPECT_EQ(connect->code, ErrorCode::kFailedPrecondition);
  EXPECT_EQ(connect->field, "modbus_unit");
  Result<GripperStatus> move = driver->MoveTo(0.05, 40.0, kMoveTimeout);
  ASSERT_FALSE(move.ok());
  EXPECT_EQ(move.error().field, "modbus_unit");
  EXPECT_GE(sim->request_count(), 2u);  // the requests arrived, and changed nothing
  EXPECT_NEAR(sim->width_m(), 0.16, 1e-9);
  EXPECT_FALSE(sim->busy());
}

TEST(OnRobotRgDriverTest, DroppedConnectionMidMoveFailsCleanlyThenReconnects) {
  auto sim = StartSim(0.0, 0.02);  // 0.16 → 0 m takes 8 s
  auto driver = MakeDriver(sim->port());
  ASSERT_FALSE(driver->Connect(milliseconds(2000)));
  auto move = std::async(std::launch::async,
                         [&] { return driver->MoveTo(0.0, 40.0, milliseconds(20000)); });
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!sim->busy() && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(milliseconds(5));
  }
  ASSERT_TRUE(sim->busy());
  sim->DropConnections();
  Result<GripperStatus> interrupted = move.get();
  ASSERT_FALSE(interrupted.ok());
  EXPECT_EQ(interrupted.error().code, ErrorCode::kFailedPrecondition);
  EXPECT_NE(interrupted.error().message.find("connection closed"), std::string::npos)
      << interrupted.error().message;

  Result<GripperStatus> after = driver->ReadStatus();  // reconnects
  ASSERT_TRUE(after.ok()) << after.error().ToString();
  EXPECT_TRUE(after->busy);  // the fingers kept closing
  EXPECT_EQ(sim->connections_accepted(), 2u);
}

TEST(OnRobotRgDriverTest, StillBusyAtTheTimeoutIsDeadlineExceededAndStopHolds) {
  auto sim = StartSim(0.0, 0.02);
  auto driver = MakeDriver(sim->port());
  Result<GripperStatus> move = driver->MoveTo(0.0, 40.0, milliseconds(200));
  ASSERT_FALSE(move.ok());
  EXPECT_EQ(move.error().code, ErrorCode::kDeadlineExceeded);
  ASSERT_FALSE(driver->Stop());
  Result<GripperStatus> stopped = driver->ReadStatus();
  ASSERT_TRUE(stopped.ok());
  EXPECT_FALSE(stopped->busy);
  const double held = sim->width_m();
  EXPECT_LT(held, 0.16);
  std::this_thread::sleep_for(milliseconds(100));
  EXPECT_DOUBLE_EQ(sim->width_m(), held);
}

TEST(OnRobotRgDriverTest, NothingListeningIsAnErrorNotAHang) {
  std::uint16_t port = 0;
  {
    auto listener = net::TcpListener::Bind("127.0.0.1", 0);
    ASSERT_TRUE(listener.ok());
    port = listener->port();
  }
  auto driver = MakeDriver(port);
  EXPECT_TRUE(driver->Connect(milliseconds(500)));
  EXPECT_FALSE(driver->ReadStatus().ok());
}

}  // namespace
}  // namespace graspd

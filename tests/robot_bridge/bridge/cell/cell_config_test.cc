#include "robot_bridge/bridge/cell/cell_config.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/support/test_data.h"

namespace graspd::bridge {
namespace {

TEST(CellConfigTest, TheExampleCellFileParses) {
  std::ifstream in(graspd::testing::SourcePath("robot_bridge/bridge/cell.example.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  Result<CellConfig> cell = ParseCellConfig(text.str());
  ASSERT_TRUE(cell.ok()) << cell.error().ToString();
  EXPECT_EQ(cell->robot_name, "cell-1");
  ASSERT_EQ(cell->arms.size(), 1u);
  EXPECT_EQ(cell->arms[0].gripper_type, "onrobot_rg6");
  EXPECT_EQ(cell->arms[0].reverse_port, 50001);
  EXPECT_NEAR(cell->arms[0].X_WBase.translation().y(), -0.45, 1e-12);
}

TEST(CellConfigTest, BadValuesNameTheirKey) {
  auto field_of = [](const std::string& yaml) {
    Result<CellConfig> cell = ParseCellConfig(yaml);
    return cell.ok() ? std::string("ok") : cell.error().field;
  };
  const std::string arm = "arms:\n  - name: a\n";
  EXPECT_EQ(field_of("arms: []\n"), "robot_name");
  EXPECT_EQ(field_of("robot_name: r\n"), "arms");
  EXPECT_EQ(field_of("robot_name: r\n" + arm + "    external_control: {watchdog_ms: 0}\n"),
            "arms[0].external_control.watchdog_ms");
  EXPECT_EQ(field_of("robot_name: r\n" + arm + "    caps: {max_joint_speed_rad_s: 4.0}\n"),
            "arms[0].caps.max_joint_speed_rad_s");
  EXPECT_EQ(field_of("robot_name: r\n" + arm + "    controller: {rtde_port: 70000}\n"),
            "arms[0].controller.rtde_port");
  EXPECT_EQ(field_of("robot_name: r\n" + arm + "    base: {position: [1, 2]}\n"),
            "arms[0].base.position");
  EXPECT_EQ(field_of("robot_name: r\n" + arm + "  - name: a\n"), "arms[1].name");
  EXPECT_EQ(field_of("robot_name: r\n" + arm + "    home_q: [0, 0, x, 0, 0, 0]\n"),
            "arms[0].home_q");
  EXPECT_EQ(field_of("robot_name: r\n" + arm + "    gripper: {tcp_offset_m: fast}\n"),
            "arms[0].gripper.tcp_offset_m");
  EXPECT_EQ(field_of("robot_name: [\n"), "cell");
  EXPECT_EQ(field_of("robot_name: r\n" + arm), "ok");
}

// Regression (fuzz/cell_config_fuzzer.cc): a section written as a scalar made
// yaml-cpp's operator[] throw out of ParseCellConfig and end graspd-bridge.
TEST(CellConfigTest, ScalarSectionIsAnErrorNotACrash) {
  const std::string crash =
      "robot_name: cell-1\narms:\n  - name: left\n    external_control: 50001\n";
  Result<CellConfig> cell = ParseCellConfig(crash);
  ASSERT_FALSE(cell.ok());
  EXPECT_EQ(cell.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(cell.error().field, "cell");
  for (const char* section : {"controller", "gripper", "workspace", "caps", "base"}) {
    const std::string yaml =
        "robot_name: r\narms:\n  - name: a\n    " + std::string(section) + ": 7\n";
    EXPECT_FALSE(ParseCellConfig(yaml).ok()) << section;
  }
}

// Finding 10: timeouts have cell-side bounds, and a value out of them is a
// config error naming its key (a watchdog not above the 20 ms keepalive used
// to abort graspd-bridge through a CHECK when the arm was created).
TEST(CellConfigTest, TimeoutsOutsideTheirBoundsAreConfigErrors) {
  auto error_of = [](const std::string& yaml) {
    Result<CellConfig> cell = ParseCellConfig(yaml);
    return cell.ok() ? std::string("ok") : cell.error().field + ": " + cell.error().message;
  };
  const std::string arm = "arms:\n  - name: a\n";
  const std::string watchdog = "arms[0].external_control.watchdog_ms: ";
  EXPECT_EQ(error_of("robot_name: r\n" + arm + "    external_control: {watchdog_ms: 20}\n")
                .rfind(watchdog, 0),
            0u)
      << "watchdog_ms 20 (not above the 20 ms keepalive) was accepted";
  EXPECT_EQ(error_of("robot_name: r\n" + arm + "    external_control: {watchdog_ms: 60000}\n")
                .rfind(watchdog, 0),
            0u)
      << "watchdog_ms 60000 (a minute of motion without the bridge) was accepted";
  EXPECT_EQ(error_of("robot_name: r\n" + arm + "    external_control: {watchdog_ms: 21}\n"), "ok");
  EXPECT_EQ(error_of("robot_name: r\nheartbeat_period_ms: 100000\n" + arm)
                .rfind("heartbeat_period_ms: ", 0),
            0u)
      << "a 100 s heartbeat period was accepted";
}

TEST(CellConfigTest, AGraspdHeartbeatTimeoutAboveTheCellsMaximumIsClamped) {
  CellConfig cell;
  cell.heartbeat_period_ms = 200;
  cell.max_heartbeat_timeout_ms = 2000;
  bool clamped = false;
  EXPECT_EQ(EffectiveHeartbeatTimeoutMs(cell, 1000, &clamped), 1000);
  EXPECT_FALSE(clamped);
  EXPECT_EQ(EffectiveHeartbeatTimeoutMs(cell, 3'600'000, &clamped), 2000);
  EXPECT_TRUE(clamped);
  EXPECT_EQ(EffectiveHeartbeatTimeoutMs(cell, 10, &clamped), 400);  // 2 heartbeat periods
  EXPECT_FALSE(clamped);
  EXPECT_EQ(EffectiveHeartbeatTimeoutMs(cell, 0, &clamped), 2000);  // none announced
  auto field_of = [](const std::string& yaml) {
    Result<CellConfig> parsed = ParseCellConfig(yaml);
    return parsed.ok() ? std::string("ok") : parsed.error().field;
  };
  const std::string arm = "arms:\n  - name: a\n";
  EXPECT_EQ(field_of("robot_name: r\nmax_heartbeat_timeout_ms: 120000\n" + arm),
            "max_heartbeat_timeout_ms");
  EXPECT_EQ(field_of("robot_name: r\nmax_watchdog_ms: 10\n" + arm), "max_watchdog_ms");
  EXPECT_EQ(field_of("robot_name: r\nmax_watchdog_ms: 1000\n" + arm +
                     "    external_control: {watchdog_ms: 800}\n"),
            "ok");
}

TEST(CellConfigTest, ArmsAreNotEnabledByTheBridgeUnlessTheCellSaysSo) {
  Result<CellConfig> cell = ParseCellConfig(
      "robot_name: r\narms:\n  - name: a\n  - name: b\n"
      "    auto_enable: true\n");
  ASSERT_TRUE(cell.ok()) << cell.error().ToString();
  EXPECT_FALSE(cell->arms[0].auto_enable);
  EXPECT_TRUE(cell->arms[1].auto_enable);
}

TEST(CellConfigTest, JointLimitsAndTheGripperEnvelopeAreRead) {
  Result<CellConfig> cell = ParseCellConfig(
      "robot_name: r\narms:\n  - name: a\n"
      "    joint_limits: {min_rad: [-3, -3, -2, -3, -3, -3], max_rad: [3, 0, 2, 3, 3, 3]}\n"
      "    gripper: {body_size_m: [0.1, 0.08], finger_size_m: [0.02, 0.03, 0.05]}\n");
  ASSERT_TRUE(cell.ok()) << cell.error().ToString();
  EXPECT_DOUBLE_EQ(cell->arms[0].max_q_rad[1], 0.0);
  EXPECT_DOUBLE_EQ(cell->arms[0].min_q_rad[2], -2.0);
  EXPECT_DOUBLE_EQ(cell->arms[0].body_size_m.x(), 0.1);
  EXPECT_DOUBLE_EQ(cell->arms[0].finger_size_m.z(), 0.05);
  auto field_of = [](const std::string& yaml) {
    Result<CellConfig> parsed = ParseCellConfig(yaml);
    return parsed.ok() ? std::string("ok") : parsed.error().field;
  };
  EXPECT_EQ(field_of("robot_name: r\narms:\n  - name: a\n"
                     "    joint_limits: {max_rad: [3, 3, 4, 3, 3, 3]}\n"),
            "arms[0].joint_limits.min_rad[2]");
  EXPECT_EQ(field_of("robot_name: r\narms:\n  - name: a\n"
                     "    joint_limits: {min_rad: [3, 3, 4]}\n"),
            "arms[0].joint_limits.min_rad");
  EXPECT_EQ(field_of("robot_name: r\narms:\n  - name: a\n"
                     "    gripper: {finger_size_m: [0.02, -1, 0.05]}\n"),
            "arms[0].gripper.finger_size_m");
}

}  // namespace
}  // namespace graspd::bridge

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

}  // namespace
}  // namespace graspd::bridge

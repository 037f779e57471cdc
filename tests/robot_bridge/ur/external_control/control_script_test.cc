#include "robot_bridge/ur/external_control/control_script.h"

#include <gtest/gtest.h>

namespace graspd::ur {
namespace {

ControlScriptParams Params() { return {"10.0.0.5", 50001, 50003, 50004, 100}; }

TEST(ControlScript, HeaderRoundTripsThroughTheParser) {
  auto script = MakeControlScript(Params());
  ASSERT_TRUE(script.ok());
  EXPECT_EQ(script->rfind("def graspd_external_control():\n", 0), 0u);
  EXPECT_EQ(script->substr(script->size() - 4), "end\n");
  EXPECT_NE(script->find("socket_read_binary_integer(8, \"reverse_socket\", read_timeout)"),
            std::string::npos);
  auto parsed = ParseControlScript(*script);
  ASSERT_TRUE(parsed.has_value());
  ASSERT_TRUE(parsed->ok()) << parsed->error().ToString();
  EXPECT_EQ((*parsed)->host, "10.0.0.5");
  EXPECT_EQ((*parsed)->reverse_port, 50001);
  EXPECT_EQ((*parsed)->trajectory_port, 50003);
  EXPECT_EQ((*parsed)->script_command_port, 50004);
  EXPECT_EQ((*parsed)->read_timeout_ms, 100);
}

TEST(ControlScript, RefusesValuesThatCannotBeWrittenSafely) {
  ControlScriptParams p = Params();
  p.host = "evil\")\nhalt\n#";
  EXPECT_EQ(MakeControlScript(p).error().field, "host");
  p = Params();
  p.read_timeout_ms = 0;  // would block the robot forever
  EXPECT_EQ(MakeControlScript(p).error().field, "read_timeout_ms");
  p = Params();
  p.trajectory_port = 0;
  EXPECT_FALSE(MakeControlScript(p).ok());
}

TEST(ControlScript, OtherProgramsAreNotOurs) {
  EXPECT_FALSE(ParseControlScript("def other():\n  movej([0,0,0,0,0,0])\nend\n").has_value());
  EXPECT_FALSE(ParseControlScript("stopj(2)\n").has_value());
}

TEST(ControlScript, MalformedHeaderIsAnError) {
  std::string script = MakeControlScript(Params()).value();
  const std::string good = "GRASPD_READ_TIMEOUT_MS = 100";
  script.replace(script.find(good), good.size(), "GRASPD_READ_TIMEOUT_MS = 0");
  auto parsed = ParseControlScript(script);
  ASSERT_TRUE(parsed.has_value());
  ASSERT_FALSE(parsed->ok());
  EXPECT_EQ(parsed->error().field, "GRASPD_READ_TIMEOUT_MS");
}

}  // namespace
}  // namespace graspd::ur

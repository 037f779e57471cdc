#include "robot_bridge/ur/primary/primary_protocol.h"

#include <gtest/gtest.h>

namespace graspd::ur {
namespace {

PrimaryRobotState SampleState() {
  PrimaryRobotState s;
  s.timestamp_us = 123456789;
  s.power_on = true;
  s.protective_stopped = true;
  s.program_running = true;
  s.robot_mode = RobotMode::kRunning;
  s.speed_scaling = 0.5;
  s.q_actual = {0.1, -1.2, 1.3, -1.4, -1.5, 0.6};
  s.q_target = {0.2, -1.1, 1.2, -1.3, -1.4, 0.5};
  s.qd_actual = {0.01, 0.02, 0.03, 0.04, 0.05, 0.06};
  s.tcp_pose = {0.4, -0.1, 0.3, 3.14, 0.0, 0.1};
  return s;
}

// Feeds `bytes` in chunks of `chunk` and collects every package.
std::vector<PrimaryPackage> Parse(const std::vector<std::uint8_t>& bytes, std::size_t chunk) {
  PrimaryStreamParser parser;
  std::vector<PrimaryPackage> packages;
  for (std::size_t at = 0; at < bytes.size(); at += chunk) {
    const std::size_t n = std::min(chunk, bytes.size() - at);
    parser.Append(std::span<const std::uint8_t>(bytes.data() + at, n));
    for (;;) {
      auto next = parser.Next();
      EXPECT_TRUE(next.ok());
      if (!next.ok() || !next->has_value()) break;
      packages.push_back(**next);
    }
  }
  return packages;
}

TEST(PrimaryProtocol, RobotStateHasTheControllersLengths) {
  const std::vector<std::uint8_t> bytes = EncodeRobotState(SampleState());
  // 5-byte header + ROBOT_MODE_DATA (47) + JOINT_DATA (251) + CARTESIAN_INFO (101).
  ASSERT_EQ(bytes.size(), 5u + 47u + 251u + 101u);
  EXPECT_EQ(bytes[4], kPrimaryRobotState);
  EXPECT_EQ(bytes[3], static_cast<std::uint8_t>(bytes.size() & 0xff));
  EXPECT_EQ(bytes[5 + 3], 47);  // first sub-package length (big-endian low byte)
  EXPECT_EQ(bytes[5 + 4], kSubRobotModeData);
  EXPECT_EQ(bytes[5 + 47 + 4], kSubJointData);
}

TEST(PrimaryProtocol, SplitByteByByteAndMergedPackagesParse) {
  std::vector<std::uint8_t> stream = EncodeVersionMessage(PrimaryVersion{}, 5);
  for (int i = 0; i < 3; ++i) {
    const auto state = EncodeRobotState(SampleState());
    stream.insert(stream.end(), state.begin(), state.end());
  }
  for (std::size_t chunk : {std::size_t{1}, std::size_t{7}, stream.size()}) {
    const std::vector<PrimaryPackage> packages = Parse(stream, chunk);
    ASSERT_EQ(packages.size(), 4u) << "chunk " << chunk;
    EXPECT_EQ(packages[0].type, kPrimaryRobotMessage);
    auto version = DecodeVersionMessage(packages[0].body);
    ASSERT_TRUE(version.ok());
    ASSERT_TRUE(version->has_value());
    EXPECT_EQ((*version)->project_name, "URControl");
    for (std::size_t i = 1; i < 4; ++i) {
      ASSERT_EQ(packages[i].type, kPrimaryRobotState);
      auto state = DecodeRobotState(packages[i].body);
      ASSERT_TRUE(state.ok()) << state.error().ToString();
      EXPECT_TRUE(state->has_mode_data && state->has_joint_data && state->has_cartesian_info);
      EXPECT_EQ(state->robot_mode, RobotMode::kRunning);
      EXPECT_TRUE(state->protective_stopped);
      EXPECT_TRUE(state->program_running);
      EXPECT_DOUBLE_EQ(state->speed_scaling, 0.5);
      EXPECT_EQ(state->q_actual, SampleState().q_actual);
      EXPECT_EQ(state->q_target, SampleState().q_target);
      EXPECT_EQ(state->qd_actual, SampleState().qd_actual);
      EXPECT_EQ(state->tcp_pose, SampleState().tcp_pose);
      EXPECT_EQ(state->timestamp_us, 123456789u);
    }
  }
}

TEST(PrimaryProtocol, VersionRoundTrips) {
  PrimaryVersion v;
  v.major = 5;
  v.minor = 11;
  v.bugfix = 1;
  v.build = 108318;
  v.build_date = "22-03-2022";
  const auto bytes = EncodeVersionMessage(v, 42);
  auto decoded = DecodeVersionMessage(std::span<const std::uint8_t>(bytes).subspan(5));
  ASSERT_TRUE(decoded.ok());
  ASSERT_TRUE(decoded->has_value());
  EXPECT_EQ((*decoded)->ToString(), "5.11.1.108318");
  EXPECT_EQ((*decoded)->build_date, "22-03-2022");
}

// Regression (fuzz/primary_fuzzer): a version message cut after its 10-byte
// header read the project name's length byte past the end of the body.
TEST(PrimaryProtocol, VersionMessageCutAtAnyLengthIsACleanError) {
  PrimaryVersion v;
  v.project_name = "URControl";
  v.build_date = "22-03-2022";
  const auto bytes = EncodeVersionMessage(v, 42);
  const auto body = std::span<const std::uint8_t>(bytes).subspan(5);
  for (std::size_t n = 0; n < body.size(); ++n) {
    // Copied so that AddressSanitizer sees the end of each cut.
    const std::vector<std::uint8_t> cut(body.begin(),
                                        body.begin() + static_cast<std::ptrdiff_t>(n));
    auto decoded = DecodeVersionMessage(cut);
    if (n < 10 + 1 + v.project_name.size() + 10) {
      EXPECT_FALSE(decoded.ok()) << n;
    }
  }
}

TEST(PrimaryProtocol, MalformedPackageLengthIsACleanError) {
  for (std::uint32_t length : {0u, 4u, 0x7fffffffu}) {
    PrimaryStreamParser parser;
    const std::uint8_t header[5] = {static_cast<std::uint8_t>(length >> 24),
                                    static_cast<std::uint8_t>(length >> 16),
                                    static_cast<std::uint8_t>(length >> 8),
                                    static_cast<std::uint8_t>(length), kPrimaryRobotState};
    parser.Append(header);
    auto next = parser.Next();
    ASSERT_FALSE(next.ok()) << length;
    EXPECT_EQ(next.error().code, ErrorCode::kInvalidArgument);
    EXPECT_EQ(next.error().field, "package.length");
  }
}

TEST(PrimaryProtocol, SubPackageLengthBeyondThePackageIsAnError) {
  std::vector<std::uint8_t> bytes = EncodeRobotState(SampleState());
  std::vector<std::uint8_t> body(bytes.begin() + 5, bytes.end());
  body[3] = 0xff;  // ROBOT_MODE_DATA claims more bytes than the body holds
  body[2] = 0xff;
  auto state = DecodeRobotState(body);
  ASSERT_FALSE(state.ok());
  EXPECT_EQ(state.error().field, "robot_state.sub_package.length");
  // A truncated JOINT_DATA (known type, too short) is refused, not read past its end.
  body = std::vector<std::uint8_t>(bytes.begin() + 5, bytes.end());
  body[47 + 3] = 20;
  body[47 + 2] = 0;
  EXPECT_FALSE(DecodeRobotState(std::span<const std::uint8_t>(body).first(47 + 20)).ok());
}

TEST(PrimaryProtocol, UnknownSubPackagesAreSkipped) {
  std::vector<std::uint8_t> bytes = EncodeRobotState(SampleState());
  std::vector<std::uint8_t> body(bytes.begin() + 5, bytes.end());
  const std::vector<std::uint8_t> masterboard = {0, 0, 0, 8, 3, 1, 2, 3};  // MASTERBOARD_DATA
  body.insert(body.begin(), masterboard.begin(), masterboard.end());
  auto state = DecodeRobotState(body);
  ASSERT_TRUE(state.ok());
  EXPECT_EQ(state->q_actual, SampleState().q_actual);
}

}  // namespace
}  // namespace graspd::ur

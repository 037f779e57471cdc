#include "robot_bridge/ur/rtde/rtde_data.h"

#include <gtest/gtest.h>

namespace graspd::ur::rtde {
namespace {

TEST(RtdeDataTest, VariableTablesKnowTheStateRecipeAndRegisters) {
  const std::vector<DataType> expected = {
      DataType::kDouble,   DataType::kVector6d, DataType::kVector6d,
      DataType::kVector6d, DataType::kVector6d, DataType::kInt32,
      DataType::kInt32,    DataType::kDouble,   DataType::kUint32};
  ASSERT_EQ(StateRecipe().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    auto type = OutputVariableType(StateRecipe()[i]);
    ASSERT_TRUE(type) << StateRecipe()[i];
    EXPECT_EQ(*type, expected[i]) << StateRecipe()[i];
  }
  EXPECT_EQ(OutputVariableType("output_int_register_47"), DataType::kInt32);
  EXPECT_FALSE(OutputVariableType("output_int_register_48"));
  EXPECT_FALSE(OutputVariableType("output_int_register_"));
  EXPECT_FALSE(OutputVariableType("actual_joy"));
  EXPECT_EQ(InputVariableType("input_double_register_3"), DataType::kDouble);
  EXPECT_FALSE(InputVariableType("actual_q"));
  EXPECT_EQ(ParseDataType("VECTOR6INT32"), DataType::kVector6Int32);
  EXPECT_FALSE(ParseDataType("NOT_FOUND"));
}

TEST(RtdeDataTest, DataPackageEncodesEveryTypeBigEndianAndDecodesBack) {
  const std::vector<Value> values = {true,
                                     std::uint8_t{7},
                                     std::uint32_t{0x01020304},
                                     std::uint64_t{0x0102030405060708ull},
                                     std::int32_t{-2},
                                     1.5,
                                     std::array<double, 3>{1, 2, 3},
                                     std::array<double, 6>{0.1, -0.2, 0.3, -0.4, 0.5, -0.6},
                                     std::array<std::int32_t, 6>{253, 253, 253, 253, 253, -1},
                                     std::array<std::uint32_t, 6>{1, 2, 3, 4, 5, 6}};
  std::vector<DataType> types;
  std::size_t size = 1;
  for (const Value& v : values) {
    types.push_back(TypeOf(v));
    size += DataTypeSize(TypeOf(v));
  }
  const auto payload = EncodeDataPackage(3, values);
  ASSERT_EQ(payload.size(), size);
  EXPECT_EQ(payload[0], 3);
  EXPECT_EQ(payload[1], 1);      // BOOL true
  EXPECT_EQ(payload[3], 0x01);   // UINT32 most significant byte first
  EXPECT_EQ(payload[15], 0xFF);  // INT32 -2 = FF FF FF FE
  EXPECT_EQ(payload[18], 0xFE);
  std::uint8_t recipe = 0;
  auto decoded = DecodeDataPackage(payload, types, &recipe);
  ASSERT_TRUE(decoded.ok()) << decoded.error().message;
  EXPECT_EQ(recipe, 3);
  EXPECT_EQ(*decoded, values);

  auto shorter = std::span<const std::uint8_t>(payload.data(), payload.size() - 1);
  EXPECT_FALSE(DecodeDataPackage(shorter, types, &recipe).ok());
  auto longer = payload;
  longer.push_back(0);
  EXPECT_FALSE(DecodeDataPackage(longer, types, &recipe).ok());
}

TEST(RtdeDataTest, StateFieldsRoundTripThroughTheRecipe) {
  UrState state;
  state.timestamp_s = 12.5;
  state.actual_q = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  state.actual_qd = {1, 2, 3, 4, 5, 6};
  state.target_q = {-0.1, -0.2, -0.3, -0.4, -0.5, -0.6};
  state.actual_TCP_pose = {0.4, 0.1, 0.3, 3.14, 0, 0};
  state.robot_mode = RobotMode::kRunning;
  state.safety_mode = SafetyMode::kProtectiveStop;
  state.speed_scaling = 0.5;
  state.program_running = true;
  UrState back;
  for (const std::string& name : StateRecipe()) {
    const Value value = OutputValueFromState(name, state);
    EXPECT_EQ(TypeOf(value), *OutputVariableType(name)) << name;
    EXPECT_FALSE(ApplyOutputValue(name, value, &back)) << name;
  }
  EXPECT_EQ(back.timestamp_s, 12.5);
  EXPECT_EQ(back.actual_q, state.actual_q);
  EXPECT_EQ(back.actual_qd, state.actual_qd);
  EXPECT_EQ(back.target_q, state.target_q);
  EXPECT_EQ(back.actual_TCP_pose, state.actual_TCP_pose);
  EXPECT_EQ(back.robot_mode, RobotMode::kRunning);
  EXPECT_EQ(back.safety_mode, SafetyMode::kProtectiveStop);
  EXPECT_EQ(back.speed_scaling, 0.5);
  EXPECT_TRUE(back.program_running);
  // Protective stop: bit 2 and "stopped due to safety" bit 10.
  EXPECT_EQ(std::get<std::uint32_t>(OutputValueFromState("safety_status_bits", state)),
            (1u << 2) | (1u << 10));
}

TEST(RtdeDataTest, WrongTypesAndUnknownModesAreRejected) {
  UrState state;
  EXPECT_TRUE(ApplyOutputValue("actual_q", Value{1.0}, &state));
  EXPECT_TRUE(ApplyOutputValue("robot_mode", Value{std::int32_t{42}}, &state));
  EXPECT_TRUE(ApplyOutputValue("safety_mode", Value{std::int32_t{0}}, &state));
  EXPECT_FALSE(ApplyOutputValue("joint_temperatures", Value{std::array<double, 6>{}}, &state));
}

}  // namespace
}  // namespace graspd::ur::rtde

#pragma once
// RTDE data packages: the variable types, the controller's output and input
// variable names with their types (a subset of the RTDE guide's tables, enough
// for state monitoring and the general-purpose registers), the big-endian
// value codec, and the mapping between the state recipe and UrState.
// Payload of RTDE_DATA_PACKAGE: uint8 recipe id + the recipe's values in
// order, each big-endian (BOOL and UINT8 one byte; VECTOR6D six doubles ...).

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/common/result.h"
#include "robot_bridge/ur/types/ur_types.h"

namespace graspd::ur::rtde {

enum class DataType {
  kBool,
  kUint8,
  kUint32,
  kUint64,
  kInt32,
  kDouble,
  kVector3d,
  kVector6d,
  kVector6Int32,
  kVector6Uint32,
};

// "BOOL", "UINT8", ..., "VECTOR6UINT32" as the controller names them.
const char* DataTypeName(DataType type);
std::optional<DataType> ParseDataType(std::string_view name);
std::size_t DataTypeSize(DataType type);  // bytes on the wire

using Value = std::variant<bool, std::uint8_t, std::uint32_t, std::uint64_t, std::int32_t, double,
                           std::array<double, 3>, std::array<double, 6>,
                           std::array<std::int32_t, 6>, std::array<std::uint32_t, 6>>;
DataType TypeOf(const Value& value);
Value ZeroValue(DataType type);

// The type of a controller output (input) variable, std::nullopt when the
// controller has no such variable (the setup reply says NOT_FOUND).
std::optional<DataType> OutputVariableType(std::string_view name);
std::optional<DataType> InputVariableType(std::string_view name);

// The state recipe the bridge asks for: timestamp, actual_q, actual_qd,
// target_q, actual_TCP_pose, robot_mode, safety_mode, speed_scaling,
// runtime_state.
const std::vector<std::string>& StateRecipe();

std::vector<std::uint8_t> EncodeDataPackage(std::uint8_t recipe_id, std::span<const Value> values);
// Decodes against the recipe's types; kInvalidArgument ("data_package") when
// the payload is shorter or longer than the types require.
Result<std::vector<Value>> DecodeDataPackage(std::span<const std::uint8_t> payload,
                                             std::span<const DataType> types,
                                             std::uint8_t* recipe_id);

// runtime_state (UINT32) as the controller numbers it.
enum class RuntimeState : std::uint32_t {
  kStopping = 0,
  kStopped = 1,
  kPlaying = 2,
  kPausing = 3,
  kPaused = 4,
  kResuming = 5,
};

// The value the simulated controller reports for output `name` (its type from
// OutputVariableType) in `state`; variables the simulation does not model
// (currents, registers, I/O) read as zero.
Value OutputValueFromState(std::string_view name, const UrState& state);
// Writes the recipe variable into `state` when UrState carries it (others
// are ignored); kInvalidArgument when its value has the wrong type.
MaybeError ApplyOutputValue(std::string_view name, const Value& value, UrState* state);

}  // namespace graspd::ur::rtde

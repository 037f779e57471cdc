#include "robot_bridge/ur/rtde/rtde_data.h"

#include <charconv>
#include <type_traits>

#include "robot_bridge/ur/rtde/rtde_protocol.h"

namespace graspd::ur::rtde {
namespace {

struct NamedType {
  std::string_view name;
  DataType type;
};

constexpr NamedType kOutputs[] = {
    {"timestamp", DataType::kDouble},
    {"target_q", DataType::kVector6d},
    {"target_qd", DataType::kVector6d},
    {"target_qdd", DataType::kVector6d},
    {"target_current", DataType::kVector6d},
    {"target_moment", DataType::kVector6d},
    {"actual_q", DataType::kVector6d},
    {"actual_qd", DataType::kVector6d},
    {"actual_current", DataType::kVector6d},
    {"joint_control_output", DataType::kVector6d},
    {"actual_TCP_pose", DataType::kVector6d},
    {"actual_TCP_speed", DataType::kVector6d},
    {"actual_TCP_force", DataType::kVector6d},
    {"target_TCP_pose", DataType::kVector6d},
    {"target_TCP_speed", DataType::kVector6d},
    {"actual_digital_input_bits", DataType::kUint64},
    {"joint_temperatures", DataType::kVector6d},
    {"actual_execution_time", DataType::kDouble},
    {"robot_mode", DataType::kInt32},
    {"joint_mode", DataType::kVector6Int32},
    {"safety_mode", DataType::kInt32},
    {"safety_status", DataType::kInt32},
    {"actual_tool_accelerometer", DataType::kVector3d},
    {"speed_scaling", DataType::kDouble},
    {"target_speed_fraction", DataType::kDouble},
    {"actual_momentum", DataType::kDouble},
    {"actual_main_voltage", DataType::kDouble},
    {"actual_robot_voltage", DataType::kDouble},
    {"actual_robot_current", DataType::kDouble},
    {"actual_joint_voltage", DataType::kVector6d},
    {"actual_digital_output_bits", DataType::kUint64},
    {"runtime_state", DataType::kUint32},
    {"elbow_position", DataType::kVector3d},
    {"elbow_velocity", DataType::kVector3d},
    {"robot_status_bits", DataType::kUint32},
    {"safety_status_bits", DataType::kUint32},
    {"speed_scaling_combined", DataType::kDouble},
    {"output_bit_registers0_to_31", DataType::kUint32},
    {"output_bit_registers32_to_63", DataType::kUint32},
};

constexpr NamedType kInputs[] = {
    {"speed_slider_mask", DataType::kUint32},
    {"speed_slider_fraction", DataType::kDouble},
    {"standard_digital_output_mask", DataType::kUint8},
    {"standard_digital_output", DataType::kUint8},
    {"configurable_digital_output_mask", DataType::kUint8},
    {"configurable_digital_output", DataType::kUint8},
    {"tool_digital_output_mask", DataType::kUint8},
    {"tool_digital_output", DataType::kUint8},
    {"input_bit_registers0_to_31", DataType::kUint32},
    {"input_bit_registers32_to_63", DataType::kUint32},
};

// "<prefix><n>" with first <= n <= last, e.g. output_int_register_12.
bool IsRegister(std::string_view name, std::string_view prefix, int first, int last) {
  if (!name.starts_with(prefix)) return false;
  const std::string_view digits = name.substr(prefix.size());
  if (digits.empty() || digits.size() > 3) return false;
  int n = -1;
  auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  return ec == std::errc() && end == digits.data() + digits.size() && n >= first && n <= last;
}

std::optional<DataType> Lookup(std::span<const NamedType> table, std::string_view name) {
  for (const NamedType& entry : table) {
    if (entry.name == name) return entry.type;
  }
  return std::nullopt;
}

template <typename T>
void WriteScalar(PayloadWriter& w, T v) {
  if constexpr (std::is_same_v<T, bool>) {
    w.U8(v ? 1 : 0);
  } else if constexpr (std::is_same_v<T, std::uint8_t>) {
    w.U8(v);
  } else if constexpr (std::is_same_v<T, std::uint32_t>) {
    w.U32(v);
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    w.U64(v);
  } else if constexpr (std::is_same_v<T, std::int32_t>) {
    w.I32(v);
  } else {
    w.Double(v);
  }
}

template <typename T>
bool ReadScalar(PayloadReader& r, T* v) {
  if constexpr (std::is_same_v<T, bool>) {
    std::uint8_t b = 0;
    if (!r.U8(&b)) return false;
    *v = b != 0;
    return true;
  } else if constexpr (std::is_same_v<T, std::uint8_t>) {
    return r.U8(v);
  } else if constexpr (std::is_same_v<T, std::uint32_t>) {
    return r.U32(v);
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    return r.U64(v);
  } else if constexpr (std::is_same_v<T, std::int32_t>) {
    return r.I32(v);
  } else {
    return r.Double(v);
  }
}

template <typename T>
struct IsArray : std::false_type {};
template <typename T, std::size_t N>
struct IsArray<std::array<T, N>> : std::true_type {};

template <typename T>
bool ReadInto(PayloadReader& r, T* v) {
  if constexpr (IsArray<T>::value) {
    for (auto& element : *v) {
      if (!ReadScalar(r, &element)) return false;
    }
    return true;
  } else {
    return ReadScalar(r, v);
  }
}

}  // namespace

const char* DataTypeName(DataType type) {
  switch (type) {
    case DataType::kBool:
      return "BOOL";
    case DataType::kUint8:
      return "UINT8";
    case DataType::kUint32:
      return "UINT32";
    case DataType::kUint64:
      return "UINT64";
    case DataType::kInt32:
      return "INT32";
    case DataType::kDouble:
      return "DOUBLE";
    case DataType::kVector3d:
      return "VECTOR3D";
    case DataType::kVector6d:
      return "VECTOR6D";
    case DataType::kVector6Int32:
      return "VECTOR6INT32";
    case DataType::kVector6Uint32:
      return "VECTOR6UINT32";
  }
  return "UNKNOWN";
}

std::optional<DataType> ParseDataType(std::string_view name) {
  for (int i = 0; i <= static_cast<int>(DataType::kVector6Uint32); ++i) {
    const auto type = static_cast<DataType>(i);
    if (name == DataTypeName(type)) return type;
  }
  return std::nullopt;
}

std::size_t DataTypeSize(DataType type) {
  switch (type) {
    case DataType::kBool:
    case DataType::kUint8:
      return 1;
    case DataType::kUint32:
    case DataType::kInt32:
      return 4;
    case DataType::kUint64:
    case DataType::kDouble:
      return 8;
    case DataType::kVector3d:
      return 24;
    case DataType::kVector6d:
      return 48;
    case DataType::kVector6Int32:
    case DataType::kVector6Uint32:
      return 24;
  }
  return 0;
}

// The variant's alternatives are declared in DataType order.
DataType TypeOf(const Value& value) { return static_cast<DataType>(value.index()); }

Value ZeroValue(DataType type) {
  switch (type) {
    case DataType::kBool:
      return false;
    case DataType::kUint8:
      return std::uint8_t{0};
    case DataType::kUint32:
      return std::uint32_t{0};
    case DataType::kUint64:
      return std::uint64_t{0};
    case DataType::kInt32:
      return std::int32_t{0};
    case DataType::kDouble:
      return 0.0;
    case DataType::kVector3d:
      return std::array<double, 3>{};
    case DataType::kVector6d:
      return std::array<double, 6>{};
    case DataType::kVector6Int32:
      return std::array<std::int32_t, 6>{};
    case DataType::kVector6Uint32:
      return std::array<std::uint32_t, 6>{};
  }
  return 0.0;
}

std::optional<DataType> OutputVariableType(std::string_view name) {
  if (auto type = Lookup(kOutputs, name)) return type;
  if (IsRegister(name, "output_int_register_", 0, 47)) return DataType::kInt32;
  if (IsRegister(name, "output_double_register_", 0, 47)) return DataType::kDouble;
  if (IsRegister(name, "output_bit_register_", 64, 127)) return DataType::kBool;
  // Outputs may also read back the input registers.
  if (IsRegister(name, "input_int_register_", 0, 47)) return DataType::kInt32;
  if (IsRegister(name, "input_double_register_", 0, 47)) return DataType::kDouble;
  if (IsRegister(name, "input_bit_register_", 64, 127)) return DataType::kBool;
  return std::nullopt;
}

std::optional<DataType> InputVariableType(std::string_view name) {
  if (auto type = Lookup(kInputs, name)) return type;
  if (IsRegister(name, "input_int_register_", 0, 47)) return DataType::kInt32;
  if (IsRegister(name, "input_double_register_", 0, 47)) return DataType::kDouble;
  if (IsRegister(name, "input_bit_register_", 64, 127)) return DataType::kBool;
  return std::nullopt;
}

const std::vector<std::string>& StateRecipe() {
  static const std::vector<std::string> recipe = {
      "timestamp",  "actual_q",    "actual_qd",     "target_q",     "actual_TCP_pose",
      "robot_mode", "safety_mode", "speed_scaling", "runtime_state"};
  return recipe;
}

std::vector<std::uint8_t> EncodeDataPackage(std::uint8_t recipe_id, std::span<const Value> values) {
  PayloadWriter w;
  w.U8(recipe_id);
  for (const Value& value : values) {
    std::visit(
        [&w](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (IsArray<T>::value) {
            for (auto element : v) WriteScalar(w, element);
          } else {
            WriteScalar(w, v);
          }
        },
        value);
  }
  return w.Take();
}

Result<std::vector<Value>> DecodeDataPackage(std::span<const std::uint8_t> payload,
                                             std::span<const DataType> types,
                                             std::uint8_t* recipe_id) {
  PayloadReader r(payload);
  if (!r.U8(recipe_id)) return InvalidArgument("data_package", "empty data package");
  std::vector<Value> values;
  values.reserve(types.size());
  for (DataType type : types) {
    Value value = ZeroValue(type);
    const bool ok = std::visit([&r](auto& v) { return ReadInto(r, &v); }, value);
    if (!ok) {
      return InvalidArgument("data_package", "payload ends inside variable " +
                                                 std::to_string(values.size()) + " (" +
                                                 DataTypeName(type) + ")");
    }
    values.push_back(value);
  }
  if (r.remaining() != 0) {
    return InvalidArgument("data_package",
                           std::to_string(r.remaining()) + " bytes beyond the recipe's variables");
  }
  return values;
}

}  // namespace graspd::ur::rtde

#pragma once
// Packed little-endian point records, as ROS sensor_msgs/PointCloud2 and
// Foxglove PointCloud carry them. The server decodes the API's PackedPointCloud
// through UnpackCloud; the client encodes through PackCloud.
// Thread-safe (no shared state).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/cloud/point_cloud.h"
#include "core/common/result.h"

namespace graspd {

enum class PackedFieldType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

struct PackedField {
  // x, y, z required (float32/float64); rgb / rgba (4 bytes, 0x??RRGGBB) or
  // r, g, b / red, green, blue (integers 0-255, floats 0-1); normal_x/y/z.
  std::string name;
  std::uint32_t offset_bytes = 0;
  PackedFieldType type = PackedFieldType::kFloat32;
  std::uint32_t count = 1;  // 0 (proto3's unset) is read as 1
};

// A view of packed records; `data` is not owned and must outlive the call.
struct PackedCloudView {
  std::uint32_t width = 0;
  std::uint32_t height = 1;
  std::vector<PackedField> fields;
  std::uint32_t point_step_bytes = 0;
  std::uint32_t row_step_bytes = 0;  // 0 = width * point_step_bytes
  std::string_view data;
  std::string frame_id;
};

// Validates and decodes. INVALID_ARGUMENT with field "<prefix>.<member>" when:
// width or height is 0 or their product exceeds `max_points`; x/y/z missing or
// not float32/float64; a field overruns point_step; row_step < width*point_step;
// data size != height * row_step ("data: 1000 bytes, expected height*row_step = 1228800").
Result<PointCloud> UnpackCloud(const PackedCloudView& view,
                               const std::string& field_prefix = "cloud",
                               std::size_t max_points = 50'000'000);

// Owned packed records: x y z float32 at 0/4/8, plus rgb (uint32 0x00RRGGBB)
// at 12 when the cloud has colours; point_step 12 or 16.
struct PackedCloud {
  std::uint32_t width = 0;
  std::uint32_t height = 1;
  std::vector<PackedField> fields;
  std::uint32_t point_step_bytes = 0;
  std::uint32_t row_step_bytes = 0;
  std::string data;
  std::string frame_id;
};
PackedCloud PackCloud(const PointCloud& cloud);

}  // namespace graspd

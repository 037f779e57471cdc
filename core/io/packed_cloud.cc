// UnpackCloud / PackCloud: packed little-endian point records <-> PointCloud.
#include "core/io/packed_cloud.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "core/io/byte_order.h"

namespace graspd {
namespace {

using io_internal::LoadLittle;
using io_internal::StoreLittle;

std::size_t TypeBytes(PackedFieldType t) {
  switch (t) {
    case PackedFieldType::kInt8:
    case PackedFieldType::kUint8:
      return 1;
    case PackedFieldType::kInt16:
    case PackedFieldType::kUint16:
      return 2;
    case PackedFieldType::kInt32:
    case PackedFieldType::kUint32:
    case PackedFieldType::kFloat32:
      return 4;
    case PackedFieldType::kFloat64:
      return 8;
  }
  return 1;
}

bool IsFloat(PackedFieldType t) {
  return t == PackedFieldType::kFloat32 || t == PackedFieldType::kFloat64;
}

// Calls sink(point index, value as double) for one field of every point.
template <typename Sink>
void ForEachValue(const PackedCloudView& view, std::size_t row_step, const PackedField& f,
                  Sink sink) {
  auto loop = [&](auto tag) {
    using T = decltype(tag);
    std::size_t i = 0;
    for (std::uint32_t v = 0; v < view.height; ++v) {
      const char* p = view.data.data() + v * row_step + f.offset_bytes;
      for (std::uint32_t u = 0; u < view.width; ++u, ++i, p += view.point_step_bytes) {
        sink(i, LoadLittle<T>(p));
      }
    }
  };
  switch (f.type) {
    case PackedFieldType::kInt8:
      loop(std::int8_t{});
      break;
    case PackedFieldType::kUint8:
      loop(std::uint8_t{});
      break;
    case PackedFieldType::kInt16:
      loop(std::int16_t{});
      break;
    case PackedFieldType::kUint16:
      loop(std::uint16_t{});
      break;
    case PackedFieldType::kInt32:
      loop(std::int32_t{});
      break;
    case PackedFieldType::kUint32:
      loop(std::uint32_t{});
      break;
    case PackedFieldType::kFloat32:
      loop(float{});
      break;
    case PackedFieldType::kFloat64:
      loop(double{});
      break;
  }
}

// Foxglove's convention: integer channels are 0-255, float channels 0-1.
template <typename T>
std::uint8_t Channel(T v) {
  double d = static_cast<double>(v);
  if constexpr (std::is_floating_point_v<T>) d *= 255.0;
  if (!(d > 0)) return 0;
  return static_cast<std::uint8_t>(std::lround(std::min(d, 255.0)));
}

const PackedField* Find(const PackedCloudView& view, std::initializer_list<const char*> names) {
  for (const char* name : names) {
    for (const PackedField& f : view.fields) {
      if (f.name == name) return &f;
    }
  }
  return nullptr;
}

}  // namespace

Result<PointCloud> UnpackCloud(const PackedCloudView& view, const std::string& field_prefix,
                               std::size_t max_points) {
  const std::string& p = field_prefix;
  if (view.width == 0) return InvalidArgument(p + ".width", "must be > 0");
  if (view.height == 0) return InvalidArgument(p + ".height", "must be > 0");
  const std::uint64_t points = std::uint64_t{view.width} * view.height;
  if (points > max_points) {
    return InvalidArgument(p + ".width", "width*height = " + std::to_string(points) +
                                             " points exceeds the limit of " +
                                             std::to_string(max_points));
  }
  if (view.point_step_bytes == 0) return InvalidArgument(p + ".point_step_bytes", "must be > 0");
  for (std::size_t i = 0; i < view.fields.size(); ++i) {
    const PackedField& f = view.fields[i];
    // proto3 leaves count at 0 when a sender does not set it: read it as 1.
    const std::uint64_t bytes =
        std::uint64_t{TypeBytes(f.type)} * std::max<std::uint32_t>(f.count, 1);
    if (std::uint64_t{f.offset_bytes} + bytes > view.point_step_bytes) {
      return InvalidArgument(
          p + ".fields", "field '" + f.name + "' (offset " + std::to_string(f.offset_bytes) + ", " +
                             std::to_string(bytes) + " bytes) overruns point_step_bytes " +
                             std::to_string(view.point_step_bytes));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (!f.name.empty() && view.fields[j].name == f.name) {
        return InvalidArgument(p + ".fields", "duplicate field '" + f.name + "'");
      }
    }
  }
  const PackedField* xyz[3] = {Find(view, {"x"}), Find(view, {"y"}), Find(view, {"z"})};
  for (int k = 0; k < 3; ++k) {
    const std::string name(1, "xyz"[k]);
    if (xyz[k] == nullptr) return InvalidArgument(p + ".fields", "missing field '" + name + "'");
    if (!IsFloat(xyz[k]->type)) {
      return InvalidArgument(p + ".fields", "field '" + name + "' must be float32 or float64");
    }
  }
  const PackedField* packed_rgb = Find(view, {"rgb", "rgba"});
  if (packed_rgb != nullptr && TypeBytes(packed_rgb->type) != 4) {
    return InvalidArgument(p + ".fields", "field '" + packed_rgb->name +
                                              "' must be a 4-byte type (uint32, int32 or float32)");
  }
  const PackedField* channels[3] = {Find(view, {"r", "red"}), Find(view, {"g", "green"}),
                                    Find(view, {"b", "blue"})};
  const bool split_rgb = packed_rgb == nullptr && channels[0] && channels[1] && channels[2];
  const PackedField* normals[3] = {Find(view, {"normal_x"}), Find(view, {"normal_y"}),
                                   Find(view, {"normal_z"})};
  const bool has_normals = normals[0] && normals[1] && normals[2];
  for (int k = 0; has_normals && k < 3; ++k) {
    if (!IsFloat(normals[k]->type)) {
      return InvalidArgument(p + ".fields",
                             "field '" + normals[k]->name + "' must be float32 or float64");
    }
  }
  const std::uint64_t min_row = std::uint64_t{view.width} * view.point_step_bytes;  // < 2^64
  const std::uint64_t row_step = view.row_step_bytes == 0 ? min_row : view.row_step_bytes;
  if (row_step < min_row) {
    return InvalidArgument(p + ".row_step_bytes",
                           "row_step_bytes " + std::to_string(row_step) +
                               " < width*point_step_bytes = " + std::to_string(min_row));
  }
  std::uint64_t expected = 0;
  if (__builtin_mul_overflow(row_step, std::uint64_t{view.height}, &expected)) {
    return InvalidArgument(p + ".data", "height*row_step overflows 64 bits");
  }
  if (view.data.size() != expected) {
    return InvalidArgument(p + ".data",
                           "data: " + std::to_string(view.data.size()) +
                               " bytes, expected height*row_step = " + std::to_string(expected));
  }

  PointCloud cloud;
  cloud.width = view.width;
  cloud.height = view.height;
  cloud.frame_id = view.frame_id;
  const std::size_t n = static_cast<std::size_t>(points);
  const std::size_t step = static_cast<std::size_t>(row_step);
  cloud.points.resize(n);
  for (int k = 0; k < 3; ++k) {
    ForEachValue(view, step, *xyz[k],
                 [&](std::size_t i, auto v) { cloud.points[i][k] = static_cast<float>(v); });
  }
  if (packed_rgb != nullptr) {
    cloud.colors.resize(n);
    ForEachValue(view, step, *packed_rgb, [&](std::size_t i, auto v) {
      if constexpr (sizeof(v) == 4) {  // checked above; other widths are never instantiated here
        const auto bits = std::bit_cast<std::uint32_t>(v);  // the pattern, whatever its type
        cloud.colors[i] =
            Rgb{static_cast<std::uint8_t>(bits >> 16), static_cast<std::uint8_t>(bits >> 8),
                static_cast<std::uint8_t>(bits)};
      }
    });
  } else if (split_rgb) {
    cloud.colors.resize(n);
    ForEachValue(view, step, *channels[0],
                 [&](std::size_t i, auto v) { cloud.colors[i].r = Channel(v); });
    ForEachValue(view, step, *channels[1],
                 [&](std::size_t i, auto v) { cloud.colors[i].g = Channel(v); });
    ForEachValue(view, step, *channels[2],
                 [&](std::size_t i, auto v) { cloud.colors[i].b = Channel(v); });
  }
  if (has_normals) {
    cloud.normals.resize(n);
    for (int k = 0; k < 3; ++k) {
      ForEachValue(view, step, *normals[k],
                   [&](std::size_t i, auto v) { cloud.normals[i][k] = static_cast<float>(v); });
    }
  }
  return cloud;
}

PackedCloud PackCloud(const PointCloud& cloud) {
  PackedCloud out;
  const bool consistent = cloud.IsConsistent();
  out.width = consistent ? cloud.width : static_cast<std::uint32_t>(cloud.size());
  out.height = consistent ? cloud.height : 1;
  out.frame_id = cloud.frame_id;
  const bool colors = cloud.has_colors() && cloud.colors.size() == cloud.size();
  out.fields = {{"x", 0, PackedFieldType::kFloat32, 1},
                {"y", 4, PackedFieldType::kFloat32, 1},
                {"z", 8, PackedFieldType::kFloat32, 1}};
  if (colors) out.fields.push_back({"rgb", 12, PackedFieldType::kUint32, 1});
  out.point_step_bytes = colors ? 16 : 12;
  out.row_step_bytes = out.width * out.point_step_bytes;
  out.data.resize(cloud.size() * out.point_step_bytes);
  char* p = out.data.data();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    for (int k = 0; k < 3; ++k, p += 4) StoreLittle(p, cloud.points[i][k]);
    if (colors) {
      const Rgb& c = cloud.colors[i];
      StoreLittle(p, (std::uint32_t{c.r} << 16) | (std::uint32_t{c.g} << 8) | c.b);
      p += 4;
    }
  }
  return out;
}

}  // namespace graspd

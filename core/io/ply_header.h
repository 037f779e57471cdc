#pragma once
// The parsed header of a PLY file. Internal to core/io.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"

namespace graspd::io_internal {

enum class PlyScalar : std::uint8_t {
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kFloat32,
  kFloat64
};

std::size_t PlyScalarBytes(PlyScalar t);
bool PlyScalarIsFloat(PlyScalar t);

struct PlyProperty {
  std::string name;
  PlyScalar type = PlyScalar::kFloat32;  // of the value, or of each list item
  bool is_list = false;
  PlyScalar count_type = PlyScalar::kUint8;  // lists only
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  // Fewest bytes one binary instance can take (lists counted as empty).
  std::size_t MinBinaryBytes() const;
  bool HasLists() const;
};

enum class PlyFormat { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0;  // first byte after "end_header\n"
  std::size_t header_lines = 0;
};

Result<PlyHeader> ParsePlyHeader(std::string_view bytes, const std::string& field);

}  // namespace graspd::io_internal

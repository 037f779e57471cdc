#pragma once
// The parsed header of a PCD file. Internal to core/io.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/io/cloud_file.h"

namespace graspd::io_internal {

struct PcdField {
  std::string name;
  std::uint32_t size_bytes = 4;  // of one element: 1, 2, 4 or 8
  char type = 'F';               // 'F' float, 'I' signed, 'U' unsigned
  std::uint32_t count = 1;       // elements per point
  std::size_t offset_bytes = 0;  // within one binary point record
  std::size_t first_value = 0;   // index of the first value on an ASCII line
  std::size_t bytes() const { return std::size_t{size_bytes} * count; }
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint32_t width = 0;
  std::uint32_t height = 1;
  std::size_t points = 0;
  PcdEncoding encoding = PcdEncoding::kAscii;
  std::size_t point_bytes = 0;  // sum of field sizes
  std::size_t values_per_point = 0;
  std::size_t data_offset = 0;  // first byte after the DATA line
  std::size_t data_line = 0;    // 1-based line number of the DATA line

  // Index into `fields`, or -1.
  int Find(std::string_view name) const;
};

// Parses and validates everything up to and including the DATA line.
// Errors carry `field` and say which header line is wrong.
Result<PcdHeader> ParsePcdHeader(std::string_view bytes, const std::string& field);

}  // namespace graspd::io_internal

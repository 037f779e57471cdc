// PCD "ascii" bodies: one point per line, values separated by blanks.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <limits>

#include "core/io/pcd_body.h"
#include "core/io/text_scan.h"

namespace graspd::io_internal {
namespace {

// What the value at a given index on a line becomes.
enum class Role : std::uint8_t { kX, kY, kZ, kRgb, kNx, kNy, kNz };

struct Wanted {
  std::size_t value_index;
  Role role;
  const PcdField* field;
};

// Packed colour in any of the spellings writers use: an integer (PCL writes
// even float "rgb" as its uint32 bit pattern) or a float holding the bits.
bool ParsePackedRgb(std::string_view token, std::uint32_t& packed) {
  std::int64_t integer = 0;
  if (ParseNumber(token, integer)) {
    if (integer < std::numeric_limits<std::int32_t>::min() ||
        integer > std::numeric_limits<std::uint32_t>::max()) {
      return false;
    }
    packed = static_cast<std::uint32_t>(integer);
    return true;
  }
  float f = 0;
  if (!ParseNumber(token, f)) return false;
  packed = std::bit_cast<std::uint32_t>(f);
  return true;
}

bool ParseCoordinate(std::string_view token, const PcdField& f, float& out) {
  if (f.size_bytes == 4) return ParseNumber(token, out);
  double d = 0;
  if (!ParseNumber(token, d)) return false;
  out = static_cast<float>(d);
  return true;
}

}  // namespace

Result<PointCloud> DecodePcdAscii(std::string_view body, const PcdHeader& header,
                                  const PcdSelection& s, const std::string& field) {
  // Each value takes a character and a separator: a cheap bound that stops a
  // huge POINTS from allocating before the data is seen.
  const std::size_t min_bytes_per_point = 2 * header.values_per_point;
  if (header.points > (body.size() + 1) / min_bytes_per_point) {
    return InvalidArgument(field, "ascii data: " + std::to_string(body.size()) +
                                      " bytes cannot hold POINTS " + std::to_string(header.points) +
                                      " of " + std::to_string(header.values_per_point) +
                                      " values each");
  }
  std::vector<Wanted> wanted;
  auto want = [&](int i, Role role) {
    if (i >= 0) wanted.push_back({header.fields[i].first_value, role, &header.fields[i]});
  };
  want(s.xyz[0], Role::kX);
  want(s.xyz[1], Role::kY);
  want(s.xyz[2], Role::kZ);
  want(s.rgb, Role::kRgb);
  want(s.normal[0], Role::kNx);
  want(s.normal[1], Role::kNy);
  want(s.normal[2], Role::kNz);
  std::sort(wanted.begin(), wanted.end(),
            [](const Wanted& a, const Wanted& b) { return a.value_index < b.value_index; });

  PointCloud cloud = AllocatePcdCloud(header, s);
  LineCursor lines(body);
  std::string_view line;
  for (std::size_t i = 0; i < header.points;) {
    if (!lines.Next(line)) {
      return InvalidArgument(field, "ascii data ends after " + std::to_string(i) +
                                        " points; header says POINTS " +
                                        std::to_string(header.points));
    }
    const std::size_t line_number = header.data_line + lines.line_number();
    std::string_view rest = line;
    std::string_view token;
    if (!NextToken(rest, token)) continue;  // blank line
    auto fail = [&](const std::string& why) {
      return InvalidArgument(field, "data line " + std::to_string(line_number) + ": " + why);
    };
    std::size_t next_wanted = 0;
    std::size_t values = 0;
    do {
      if (next_wanted < wanted.size() && wanted[next_wanted].value_index == values) {
        const Wanted& w = wanted[next_wanted++];
        bool ok = true;
        switch (w.role) {
          case Role::kX:
          case Role::kY:
          case Role::kZ:
            ok = ParseCoordinate(token, *w.field, cloud.points[i][static_cast<int>(w.role)]);
            break;
          case Role::kNx:
          case Role::kNy:
          case Role::kNz:
            ok = ParseCoordinate(token, *w.field, cloud.normals[i][static_cast<int>(w.role) - 4]);
            break;
          case Role::kRgb: {
            std::uint32_t packed = 0;
            ok = ParsePackedRgb(token, packed);
            cloud.colors[i] = UnpackRgb(packed);
            break;
          }
        }
        if (!ok) return fail("field '" + w.field->name + "': bad number " + Quoted(token));
      }
      ++values;
    } while (values <= header.values_per_point && NextToken(rest, token));
    if (values != header.values_per_point) {
      return fail(
          (values > header.values_per_point ? "more than " : "only ") +
          std::to_string(values > header.values_per_point ? header.values_per_point : values) +
          " values, expected " + std::to_string(header.values_per_point));
    }
    ++i;
  }
  return cloud;
}

}  // namespace graspd::io_internal

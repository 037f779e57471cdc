#include "core/io/pcd_header.h"

#include <limits>

#include "core/io/text_scan.h"

namespace graspd::io_internal {
namespace {

// Generous bounds that keep every size computation far from overflow.
constexpr std::uint32_t kMaxCount = 1u << 20;
constexpr std::size_t kMaxFields = 4096;
constexpr std::size_t kMaxPointBytes = std::size_t{1} << 24;

struct RawHeader {
  std::vector<std::string_view> fields, sizes, types, counts;
  bool has_width = false, has_height = false, has_points = false;
  std::uint64_t width = 0, height = 1, points = 0;
};

std::vector<std::string_view> Tokens(std::string_view rest) {
  std::vector<std::string_view> out;
  std::string_view token;
  while (NextToken(rest, token)) out.push_back(token);
  return out;
}

bool ParseEncoding(std::string_view value, PcdEncoding& encoding) {
  if (value == "ascii")
    encoding = PcdEncoding::kAscii;
  else if (value == "binary")
    encoding = PcdEncoding::kBinary;
  else if (value == "binary_compressed")
    encoding = PcdEncoding::kBinaryCompressed;
  else
    return false;
  return true;
}

// Turns the per-key token lists into typed, cross-checked fields.
MaybeError BuildFields(const RawHeader& raw, std::size_t data_line, const std::string& field,
                       PcdHeader& header) {
  auto fail = [&](const std::string& why) {
    return InvalidArgument(
        field, "header (before DATA on line " + std::to_string(data_line) + "): " + why);
  };
  if (raw.fields.empty()) return fail("missing FIELDS");
  if (raw.fields.size() > kMaxFields) return fail("too many FIELDS");
  const std::size_t n = raw.fields.size();
  if (raw.sizes.size() != n) {
    return fail("SIZE has " + std::to_string(raw.sizes.size()) + " entries, FIELDS has " +
                std::to_string(n));
  }
  if (raw.types.size() != n) {
    return fail("TYPE has " + std::to_string(raw.types.size()) + " entries, FIELDS has " +
                std::to_string(n));
  }
  if (!raw.counts.empty() && raw.counts.size() != n) {
    return fail("COUNT has " + std::to_string(raw.counts.size()) + " entries, FIELDS has " +
                std::to_string(n));
  }
  for (std::size_t i = 0; i < n; ++i) {
    PcdField f;
    f.name = std::string(raw.fields[i]);
    const std::string which = "field " + Quoted(raw.fields[i]);
    if (!ParseNumber(raw.sizes[i], f.size_bytes) ||
        (f.size_bytes != 1 && f.size_bytes != 2 && f.size_bytes != 4 && f.size_bytes != 8)) {
      return fail(which + ": SIZE " + Quoted(raw.sizes[i]) + " is not 1, 2, 4 or 8");
    }
    if (raw.types[i].size() != 1 ||
        (raw.types[i][0] != 'F' && raw.types[i][0] != 'I' && raw.types[i][0] != 'U')) {
      return fail(which + ": TYPE " + Quoted(raw.types[i]) + " is not F, I or U");
    }
    f.type = raw.types[i][0];
    if (f.type == 'F' && f.size_bytes != 4 && f.size_bytes != 8) {
      return fail(which + ": TYPE F needs SIZE 4 or 8");
    }
    if (!raw.counts.empty() &&
        (!ParseNumber(raw.counts[i], f.count) || f.count == 0 || f.count > kMaxCount)) {
      return fail(which + ": COUNT " + Quoted(raw.counts[i]) + " is not in [1, " +
                  std::to_string(kMaxCount) + "]");
    }
    f.offset_bytes = header.point_bytes;
    f.first_value = header.values_per_point;
    header.point_bytes += f.bytes();
    header.values_per_point += f.count;
    if (header.point_bytes > kMaxPointBytes) return fail("point record is too large");
    header.fields.push_back(std::move(f));
  }
  return std::nullopt;
}

MaybeError BuildSizes(const RawHeader& raw, std::size_t data_line, const std::string& field,
                      PcdHeader& header) {
  auto fail = [&](const std::string& why) {
    return InvalidArgument(
        field, "header (before DATA on line " + std::to_string(data_line) + "): " + why);
  };
  constexpr std::uint64_t kMaxDim = std::numeric_limits<std::uint32_t>::max();
  if (!raw.has_width && !raw.has_points) return fail("missing WIDTH and POINTS");
  const std::uint64_t width = raw.has_width ? raw.width : raw.points;
  const std::uint64_t height = raw.has_height ? raw.height : 1;
  if (width > kMaxDim) return fail("WIDTH " + std::to_string(width) + " is too large");
  if (height == 0 || height > kMaxDim) {
    return fail("HEIGHT " + std::to_string(height) + " is not in [1, 2^32)");
  }
  const std::uint64_t product = width * height;  // < 2^64: both < 2^32
  if (raw.has_points && raw.points != product) {
    return fail("POINTS " + std::to_string(raw.points) +
                " disagrees with WIDTH*HEIGHT = " + std::to_string(product));
  }
  header.width = static_cast<std::uint32_t>(width);
  header.height = static_cast<std::uint32_t>(height);
  header.points = static_cast<std::size_t>(product);
  return std::nullopt;
}

}  // namespace

int PcdHeader::Find(std::string_view name) const {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Result<PcdHeader> ParsePcdHeader(std::string_view bytes, const std::string& field) {
  if (bytes.empty()) return InvalidArgument(field, "empty PCD input");
  LineCursor lines(bytes);
  RawHeader raw;
  PcdHeader header;
  std::string_view line;
  while (lines.Next(line)) {
    const std::string where = "header line " + std::to_string(lines.line_number()) + ": ";
    std::string_view rest = line;
    std::string_view key;
    if (!NextToken(rest, key) || key.front() == '#') continue;
    auto number = [&](std::uint64_t& out) -> MaybeError {
      std::vector<std::string_view> values = Tokens(rest);
      if (values.size() != 1 || !ParseNumber(values[0], out)) {
        return InvalidArgument(field, where + std::string(key) + " needs one non-negative integer");
      }
      return std::nullopt;
    };
    MaybeError error;
    if (key == "VERSION" || key == "VIEWPOINT") {
      // Neither changes how the data is laid out.
    } else if (key == "FIELDS" || key == "COLUMNS") {
      raw.fields = Tokens(rest);
    } else if (key == "SIZE") {
      raw.sizes = Tokens(rest);
    } else if (key == "TYPE") {
      raw.types = Tokens(rest);
    } else if (key == "COUNT") {
      raw.counts = Tokens(rest);
    } else if (key == "WIDTH") {
      raw.has_width = true;
      error = number(raw.width);
    } else if (key == "HEIGHT") {
      raw.has_height = true;
      error = number(raw.height);
    } else if (key == "POINTS") {
      raw.has_points = true;
      error = number(raw.points);
    } else if (key == "DATA") {
      std::vector<std::string_view> values = Tokens(rest);
      if (values.size() != 1 || !ParseEncoding(values[0], header.encoding)) {
        return InvalidArgument(field, where + "DATA must be ascii, binary or binary_compressed");
      }
      header.data_offset = lines.position();
      header.data_line = lines.line_number();
      if (MaybeError e = BuildFields(raw, header.data_line, field, header)) return *e;
      if (MaybeError e = BuildSizes(raw, header.data_line, field, header)) return *e;
      return header;
    } else {
      return InvalidArgument(field,
                             where + "unknown key " + Quoted(key) + " (is this a PCD file?)");
    }
    if (error) return *error;
  }
  return InvalidArgument(
      field, "header has no DATA line (" + std::to_string(lines.line_number()) + " lines read)");
}

}  // namespace graspd::io_internal

#include "core/io/ply_header.h"

#include <utility>

#include "core/io/text_scan.h"

namespace graspd::io_internal {
namespace {

bool ParseScalarName(std::string_view name, PlyScalar& type) {
  static constexpr std::pair<std::string_view, PlyScalar> kNames[] = {
      {"char", PlyScalar::kInt8},      {"int8", PlyScalar::kInt8},
      {"uchar", PlyScalar::kUint8},    {"uint8", PlyScalar::kUint8},
      {"short", PlyScalar::kInt16},    {"int16", PlyScalar::kInt16},
      {"ushort", PlyScalar::kUint16},  {"uint16", PlyScalar::kUint16},
      {"int", PlyScalar::kInt32},      {"int32", PlyScalar::kInt32},
      {"uint", PlyScalar::kUint32},    {"uint32", PlyScalar::kUint32},
      {"float", PlyScalar::kFloat32},  {"float32", PlyScalar::kFloat32},
      {"double", PlyScalar::kFloat64}, {"float64", PlyScalar::kFloat64},
  };
  for (const auto& [spelling, t] : kNames) {
    if (name == spelling) {
      type = t;
      return true;
    }
  }
  return false;
}

std::vector<std::string_view> Tokens(std::string_view rest) {
  std::vector<std::string_view> out;
  std::string_view token;
  while (NextToken(rest, token)) out.push_back(token);
  return out;
}

}  // namespace

std::size_t PlyScalarBytes(PlyScalar t) {
  switch (t) {
    case PlyScalar::kInt8:
    case PlyScalar::kUint8:
      return 1;
    case PlyScalar::kInt16:
    case PlyScalar::kUint16:
      return 2;
    case PlyScalar::kInt32:
    case PlyScalar::kUint32:
    case PlyScalar::kFloat32:
      return 4;
    case PlyScalar::kFloat64:
      return 8;
  }
  return 1;
}

bool PlyScalarIsFloat(PlyScalar t) { return t == PlyScalar::kFloat32 || t == PlyScalar::kFloat64; }

std::size_t PlyElement::MinBinaryBytes() const {
  std::size_t bytes = 0;
  for (const PlyProperty& p : properties)
    bytes += PlyScalarBytes(p.is_list ? p.count_type : p.type);
  return bytes;
}

bool PlyElement::HasLists() const {
  for (const PlyProperty& p : properties) {
    if (p.is_list) return true;
  }
  return false;
}

Result<PlyHeader> ParsePlyHeader(std::string_view bytes, const std::string& field) {
  if (bytes.empty()) return InvalidArgument(field, "empty PLY input");
  LineCursor lines(bytes);
  std::string_view line;
  if (!lines.Next(line) || line != "ply") {
    return InvalidArgument(field, "header line 1: expected 'ply', found " + Quoted(line));
  }
  PlyHeader header;
  bool has_format = false;
  while (lines.Next(line)) {
    const std::string where = "header line " + std::to_string(lines.line_number()) + ": ";
    std::string_view rest = line;
    std::string_view key;
    if (!NextToken(rest, key)) continue;
    const std::vector<std::string_view> args = Tokens(rest);
    if (key == "comment" || key == "obj_info") continue;
    if (key == "end_header") {
      if (!has_format) return InvalidArgument(field, where + "end_header before any format line");
      header.data_offset = lines.position();
      header.header_lines = lines.line_number();
      return header;
    }
    if (key == "format") {
      if (args.size() != 2 || args[1] != "1.0") {
        return InvalidArgument(field, where + "expected 'format <encoding> 1.0'");
      }
      if (args[0] == "ascii")
        header.format = PlyFormat::kAscii;
      else if (args[0] == "binary_little_endian")
        header.format = PlyFormat::kBinaryLittleEndian;
      else if (args[0] == "binary_big_endian")
        header.format = PlyFormat::kBinaryBigEndian;
      else
        return InvalidArgument(field, where + "unknown format " + Quoted(args[0]));
      has_format = true;
    } else if (key == "element") {
      PlyElement element;
      if (args.size() != 2 || !ParseNumber(args[1], element.count)) {
        return InvalidArgument(field, where + "expected 'element <name> <count>'");
      }
      element.name = std::string(args[0]);
      header.elements.push_back(std::move(element));
    } else if (key == "property") {
      if (header.elements.empty()) {
        return InvalidArgument(field, where + "property before any element");
      }
      PlyProperty p;
      bool ok = false;
      if (args.size() == 4 && args[0] == "list") {
        p.is_list = true;
        ok = ParseScalarName(args[1], p.count_type) && !PlyScalarIsFloat(p.count_type) &&
             ParseScalarName(args[2], p.type);
        p.name = std::string(args[3]);
      } else if (args.size() == 2) {
        ok = ParseScalarName(args[0], p.type);
        p.name = std::string(args[1]);
      }
      if (!ok) {
        return InvalidArgument(field, where +
                                          "expected 'property <type> <name>' or 'property "
                                          "list <integer type> <type> <name>'");
      }
      header.elements.back().properties.push_back(std::move(p));
    } else {
      return InvalidArgument(field, where + "unknown keyword " + Quoted(key));
    }
  }
  return InvalidArgument(field, "header has no end_header line (" +
                                    std::to_string(lines.line_number()) + " lines read)");
}

}  // namespace graspd::io_internal

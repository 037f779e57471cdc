// ReadPly: walks the elements in order, skipping all but "vertex".
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/io/cloud_file.h"
#include "core/io/ply_header.h"
#include "core/io/ply_source.h"

namespace graspd {
namespace {

using io_internal::PlyElement;
using io_internal::PlyHeader;
using io_internal::PlyProperty;
using io_internal::PlyScalar;

// What a vertex property becomes: -1 nothing, 0-2 x y z, 3-5 r g b, 6-8 normal.
std::vector<int> VertexRoles(const PlyElement& vertex, bool& has_colors, bool& has_normals) {
  static const char* const kNames[9][3] = {{"x", "x", "x"},
                                           {"y", "y", "y"},
                                           {"z", "z", "z"},
                                           {"red", "diffuse_red", "r"},
                                           {"green", "diffuse_green", "g"},
                                           {"blue", "diffuse_blue", "b"},
                                           {"nx", "normal_x", "nx"},
                                           {"ny", "normal_y", "ny"},
                                           {"nz", "normal_z", "nz"}};
  std::vector<int> roles(vertex.properties.size(), -1);
  bool seen[9] = {};
  for (std::size_t i = 0; i < vertex.properties.size(); ++i) {
    const PlyProperty& p = vertex.properties[i];
    if (p.is_list) continue;
    for (int r = 0; r < 9; ++r) {
      if (!seen[r] &&
          (p.name == kNames[r][0] || p.name == kNames[r][1] || p.name == kNames[r][2])) {
        roles[i] = r;
        seen[r] = true;
        break;
      }
    }
  }
  has_colors = seen[3] && seen[4] && seen[5];
  has_normals = seen[6] && seen[7] && seen[8];
  for (int& r : roles) {
    if ((r >= 3 && r <= 5 && !has_colors) || (r >= 6 && !has_normals)) r = -1;
  }
  return roles;
}

// Integer colours are 0-255; float colours 0-1 (the PLY convention).
std::uint8_t ColorChannel(double v, PlyScalar type) {
  if (io_internal::PlyScalarIsFloat(type)) v *= 255.0;
  if (!(v > 0)) return 0;
  return static_cast<std::uint8_t>(std::lround(std::min(v, 255.0)));
}

template <typename Source>
Result<PointCloud> ReadVertices(Source& src, const PlyElement& vertex, const std::string& field) {
  bool has_colors = false, has_normals = false;
  const std::vector<int> roles = VertexRoles(vertex, has_colors, has_normals);
  for (int axis = 0; axis < 3; ++axis) {
    if (std::find(roles.begin(), roles.end(), axis) == roles.end()) {
      return InvalidArgument(
          field, std::string("vertex element has no scalar '") + "xyz"[axis] + "' property");
    }
  }
  if (vertex.count > UINT32_MAX) {
    return InvalidArgument(field, "vertex count " + std::to_string(vertex.count) + " is too large");
  }
  const std::size_t n = static_cast<std::size_t>(vertex.count);
  PointCloud cloud;
  cloud.width = static_cast<std::uint32_t>(n);
  cloud.height = 1;
  cloud.points.resize(n);
  if (has_colors) cloud.colors.resize(n);
  if (has_normals) cloud.normals.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < roles.size(); ++k) {
      const PlyProperty& p = vertex.properties[k];
      bool ok;
      if (p.is_list) {
        std::uint64_t items = 0;
        ok = src.ListCount(p.count_type, items) && src.Skip(p.type, items);
      } else {
        double v = 0;
        ok = src.Scalar(p.type, v);
        const int r = roles[k];
        if (r >= 0 && r < 3)
          cloud.points[i][r] = static_cast<float>(v);
        else if (r == 3)
          cloud.colors[i].r = ColorChannel(v, p.type);
        else if (r == 4)
          cloud.colors[i].g = ColorChannel(v, p.type);
        else if (r == 5)
          cloud.colors[i].b = ColorChannel(v, p.type);
        else if (r >= 6)
          cloud.normals[i][r - 6] = static_cast<float>(v);
      }
      if (!ok) {
        return InvalidArgument(field, "vertex " + std::to_string(i) + " property '" + p.name +
                                          "' (" + src.Where() + "): " + src.error());
      }
    }
  }
  return cloud;
}

template <typename Source>
bool SkipElement(Source& src, const PlyElement& e) {
  if (!e.HasLists()) return src.SkipFixed(e, e.count);
  for (std::uint64_t i = 0; i < e.count; ++i) {
    for (const PlyProperty& p : e.properties) {
      std::uint64_t items = 1;
      if (p.is_list && !src.ListCount(p.count_type, items)) return false;
      if (!src.Skip(p.type, items)) return false;
    }
  }
  return true;
}

template <typename Source>
Result<PointCloud> ReadBody(Source src, const PlyHeader& header, const std::string& field) {
  const bool has_vertex = std::any_of(header.elements.begin(), header.elements.end(),
                                      [](const PlyElement& e) { return e.name == "vertex"; });
  if (!has_vertex) return InvalidArgument(field, "PLY header declares no 'vertex' element");
  for (const PlyElement& e : header.elements) {
    if (e.count > src.Fits(e)) {
      return InvalidArgument(field, "element '" + e.name + "' count " + std::to_string(e.count) +
                                        " cannot fit in the data left at " + src.Where());
    }
    if (e.name == "vertex") return ReadVertices(src, e, field);
    if (!SkipElement(src, e)) {
      return InvalidArgument(field,
                             "element '" + e.name + "' (" + src.Where() + "): " + src.error());
    }
  }
  return InvalidArgument(field, "no vertex element");  // unreachable: has_vertex
}

}  // namespace

Result<PointCloud> ReadPly(std::string_view bytes, const std::string& field_prefix,
                           const DecodeLimits& limits) {
  using namespace io_internal;
  Result<PlyHeader> header = ParsePlyHeader(bytes, field_prefix);
  if (!header.ok()) return header.error();
  for (const PlyElement& e : header->elements) {
    if (e.name != "vertex") continue;
    if (MaybeError error = CheckDeclaredPoints(e.count, limits, field_prefix)) return *error;
    if (MaybeError error = AdmitDecode(e.count * kDecodedBytesPerPoint, limits)) return *error;
    break;
  }
  const std::string_view body = bytes.substr(header->data_offset);
  switch (header->format) {
    case PlyFormat::kAscii:
      return ReadBody(PlyAsciiSource(body), *header, field_prefix);
    case PlyFormat::kBinaryLittleEndian:
      return ReadBody(PlyBinarySource<false>(body), *header, field_prefix);
    case PlyFormat::kBinaryBigEndian:
      return ReadBody(PlyBinarySource<true>(body), *header, field_prefix);
  }
  return InvalidArgument(field_prefix, "unknown PLY format");
}

}  // namespace graspd

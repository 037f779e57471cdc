// STL, ascii and binary. A file is binary when its size matches the triangle
// count at byte 80 (some binary exporters start the header with "solid", so
// the keyword alone does not decide); otherwise it is ascii if it starts with
// "solid". Facets keep their own three vertices (no welding).
#include <cstdint>
#include <cstring>

#include "core/io/byte_order.h"
#include "core/io/text_scan.h"
#include "core/mesh/mesh_readers.h"

namespace graspd::mesh_internal {
namespace {

using io_internal::LineCursor;
using io_internal::NextToken;
using io_internal::Quoted;

constexpr std::size_t kHeaderBytes = 84;
constexpr std::size_t kRecordBytes = 50;

bool StartsWithSolid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() &&
         (bytes[i] == ' ' || bytes[i] == '\t' || bytes[i] == '\n' || bytes[i] == '\r')) {
    ++i;
  }
  return bytes.substr(i, 5) == "solid";
}

Result<TriangleMesh> ReadBinaryStl(std::string_view bytes, std::uint64_t count,
                                   const std::string& field) {
  if (count == 0) return InvalidArgument(field, "binary STL has no triangles");
  TriangleMesh mesh;
  mesh.vertices.reserve(3 * count);
  mesh.triangles.reserve(count);
  for (std::uint64_t t = 0; t < count; ++t) {
    const char* record = bytes.data() + kHeaderBytes + t * kRecordBytes;
    const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int v = 0; v < 3; ++v) {
      Eigen::Vector3f p;
      for (int axis = 0; axis < 3; ++axis) {
        p[axis] = io_internal::LoadLittle<float>(record + 12 + 12 * v + 4 * axis);
      }
      if (!p.allFinite()) {
        return InvalidArgument(field, "triangle " + std::to_string(t) + ": non-finite vertex");
      }
      mesh.vertices.push_back(p);
    }
    mesh.triangles.push_back({first, first + 1, first + 2});
  }
  return mesh;
}

Result<TriangleMesh> ReadAsciiStl(std::string_view bytes, const std::string& field) {
  TriangleMesh mesh;
  LineCursor lines(bytes);
  std::string_view line;
  std::vector<std::uint32_t> facet;
  bool in_facet = false;
  while (lines.Next(line)) {
    const std::string where = "line " + std::to_string(lines.line_number()) + ": ";
    std::string_view rest = line, key;
    if (!NextToken(rest, key)) continue;
    if (key == "solid" || key == "endsolid" || key == "outer" || key == "endloop") continue;
    if (key == "facet") {
      if (in_facet) return InvalidArgument(field, where + "'facet' inside a facet");
      in_facet = true;
      facet.clear();
    } else if (key == "vertex") {
      if (!in_facet) return InvalidArgument(field, where + "'vertex' outside a facet");
      facet.push_back(static_cast<std::uint32_t>(mesh.vertices.size()));
      if (MaybeError e = AppendTextVertex(rest, line, "vertex x y z", field, where, mesh)) {
        return *e;
      }
    } else if (key == "endfacet") {
      if (!in_facet || facet.size() < 3) {
        return InvalidArgument(field, where + "a facet needs at least 3 vertices");
      }
      AppendFan(facet, mesh.triangles);
      in_facet = false;
    } else {
      return InvalidArgument(field, where + "unexpected keyword " + Quoted(key));
    }
  }
  if (in_facet) return InvalidArgument(field, "ascii STL ends inside a facet");
  if (mesh.triangles.empty()) return InvalidArgument(field, "ascii STL has no facets");
  return mesh;
}

}  // namespace

Result<TriangleMesh> ReadStlMesh(std::string_view bytes, const std::string& field) {
  const bool ascii_keyword = StartsWithSolid(bytes);
  if (bytes.size() >= kHeaderBytes) {
    const std::uint64_t count = io_internal::LoadLittle<std::uint32_t>(bytes.data() + 80);
    const std::uint64_t needed = kHeaderBytes + count * kRecordBytes;
    if (needed == bytes.size() || (!ascii_keyword && needed < bytes.size())) {
      return ReadBinaryStl(bytes, count, field);
    }
    if (!ascii_keyword) {
      return InvalidArgument(field, "binary STL declares " + std::to_string(count) +
                                        " triangles (" + std::to_string(needed) +
                                        " bytes) but has " + std::to_string(bytes.size()) +
                                        " bytes");
    }
  } else if (!ascii_keyword) {
    return InvalidArgument(
        field, "binary STL needs at least 84 bytes, found " + std::to_string(bytes.size()));
  }
  return ReadAsciiStl(bytes, field);
}

}  // namespace graspd::mesh_internal

// PLY meshes: the "vertex" element's x y z and the "face" element's
// vertex_indices (or vertex_index) list, walking the elements in file order
// and skipping every other property and element. Built on core/io's PLY
// header parser and bounds-checked body sources.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/io/ply_header.h"
#include "core/io/ply_source.h"
#include "core/mesh/mesh_readers.h"

namespace graspd::mesh_internal {
namespace {

using io_internal::PlyElement;
using io_internal::PlyHeader;
using io_internal::PlyProperty;

template <typename Source>
bool SkipProperty(Source& src, const PlyProperty& p) {
  std::uint64_t items = 1;
  if (p.is_list && !src.ListCount(p.count_type, items)) return false;
  return src.Skip(p.type, items);
}

template <typename Source>
MaybeError ReadVertices(Source& src, const PlyElement& e, const std::string& field,
                        TriangleMesh& mesh) {
  int role[3] = {-1, -1, -1};
  for (std::size_t k = 0; k < e.properties.size(); ++k) {
    const PlyProperty& p = e.properties[k];
    for (int axis = 0; axis < 3; ++axis) {
      if (!p.is_list && role[axis] < 0 && p.name == std::string(1, "xyz"[axis])) {
        role[axis] = static_cast<int>(k);
      }
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (role[axis] < 0) {
      return InvalidArgument(field,
                             std::string("vertex element has no '") + "xyz"[axis] + "' property");
    }
  }
  if (e.count >= std::numeric_limits<std::uint32_t>::max()) {
    return InvalidArgument(field, "vertex count " + std::to_string(e.count) + " is too large");
  }
  mesh.vertices.resize(static_cast<std::size_t>(e.count));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const PlyProperty& p = e.properties[k];
      bool ok = true;
      double v = 0;
      if (static_cast<int>(k) == role[0] || static_cast<int>(k) == role[1] ||
          static_cast<int>(k) == role[2]) {
        ok = src.Scalar(p.type, v);
        const int axis = static_cast<int>(k) == role[0]   ? 0
                         : static_cast<int>(k) == role[1] ? 1
                                                          : 2;
        mesh.vertices[i][axis] = static_cast<float>(v);
      } else {
        ok = SkipProperty(src, p);
      }
      if (!ok) {
        return InvalidArgument(
            field, "vertex " + std::to_string(i) + " (" + src.Where() + "): " + src.error());
      }
    }
    if (!mesh.vertices[i].allFinite()) {
      return InvalidArgument(field, "vertex " + std::to_string(i) + " is not finite");
    }
  }
  return std::nullopt;
}

template <typename Source>
MaybeError ReadFaces(Source& src, const PlyElement& e, const std::string& field,
                     TriangleMesh& mesh) {
  const auto list = std::find_if(e.properties.begin(), e.properties.end(), [](const auto& p) {
    return p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index");
  });
  if (list == e.properties.end()) {
    return InvalidArgument(field, "face element has no vertex_indices list");
  }
  std::vector<std::uint32_t> polygon;
  for (std::uint64_t f = 0; f < e.count; ++f) {
    const std::string where = "face " + std::to_string(f);
    for (const PlyProperty& p : e.properties) {
      if (&p != &*list) {
        if (!SkipProperty(src, p)) {
          return InvalidArgument(field, where + " (" + src.Where() + "): " + src.error());
        }
        continue;
      }
      std::uint64_t n = 0;
      if (!src.ListCount(p.count_type, n)) {
        return InvalidArgument(field, where + " (" + src.Where() + "): " + src.error());
      }
      if (n < 3) return InvalidArgument(field, where + ": needs at least 3 vertices");
      polygon.clear();
      for (std::uint64_t k = 0; k < n; ++k) {
        double v = 0;
        if (!src.Scalar(p.type, v)) {
          return InvalidArgument(field, where + " (" + src.Where() + "): " + src.error());
        }
        // Checked against the vertex count once every element is read.
        if (!(v >= 0) || v >= std::numeric_limits<std::uint32_t>::max() || v != std::floor(v)) {
          return InvalidArgument(field, where + ": bad vertex index " + std::to_string(v));
        }
        polygon.push_back(static_cast<std::uint32_t>(v));
      }
      AppendFan(polygon, mesh.triangles);
    }
  }
  return std::nullopt;
}

template <typename Source>
Result<TriangleMesh> ReadBody(Source src, const PlyHeader& header, const std::string& field) {
  TriangleMesh mesh;
  bool has_vertex = false, has_face = false;
  for (const PlyElement& e : header.elements) {
    if (e.count > src.Fits(e)) {
      return InvalidArgument(field, "element '" + e.name + "' count " + std::to_string(e.count) +
                                        " cannot fit in the data left at " + src.Where());
    }
    MaybeError error;
    if (e.name == "vertex" && !has_vertex) {
      has_vertex = true;
      error = ReadVertices(src, e, field, mesh);
    } else if (e.name == "face" && !has_face) {
      has_face = true;
      error = ReadFaces(src, e, field, mesh);
    } else {
      for (std::uint64_t i = 0; i < e.count && !error; ++i) {
        for (const PlyProperty& p : e.properties) {
          if (!SkipProperty(src, p)) {
            error = InvalidArgument(
                field, "element '" + e.name + "' (" + src.Where() + "): " + src.error());
            break;
          }
        }
      }
    }
    if (error) return *error;
  }
  if (!has_vertex) return InvalidArgument(field, "PLY declares no 'vertex' element");
  if (!has_face) return InvalidArgument(field, "PLY declares no 'face' element");
  for (const auto& t : mesh.triangles) {
    for (std::uint32_t i : t) {
      if (i >= mesh.vertices.size()) {
        return InvalidArgument(field, "face vertex index " + std::to_string(i) +
                                          " exceeds the vertex count " +
                                          std::to_string(mesh.vertices.size()));
      }
    }
  }
  if (mesh.triangles.empty()) return InvalidArgument(field, "PLY has no (non-degenerate) faces");
  return mesh;
}

}  // namespace

Result<TriangleMesh> ReadPlyMesh(std::string_view bytes, const std::string& field) {
  using namespace io_internal;
  Result<PlyHeader> header = ParsePlyHeader(bytes, field);
  if (!header.ok()) return header.error();
  const std::string_view body = bytes.substr(header->data_offset);
  switch (header->format) {
    case PlyFormat::kAscii:
      return ReadBody(PlyAsciiSource(body), *header, field);
    case PlyFormat::kBinaryLittleEndian:
      return ReadBody(PlyBinarySource<false>(body), *header, field);
    case PlyFormat::kBinaryBigEndian:
      return ReadBody(PlyBinarySource<true>(body), *header, field);
  }
  return InvalidArgument(field, "unknown PLY format");
}

}  // namespace graspd::mesh_internal

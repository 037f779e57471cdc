// OBJ: "v" and "f" statements; everything else is ignored. Positive face
// indices may refer to vertices defined later in the file, so they are checked
// once the whole file is read; negative ones are relative to the vertices so far.
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/io/text_scan.h"
#include "core/mesh/mesh_readers.h"

namespace graspd::mesh_internal {
namespace {

using io_internal::LineCursor;
using io_internal::NextToken;
using io_internal::ParseNumber;
using io_internal::Quoted;

// "i", "i/t", "i//n", "i/t/n" → i; false on anything else.
bool ParseFaceIndex(std::string_view token, std::int64_t& index) {
  const std::size_t slash = token.find('/');
  return ParseNumber(token.substr(0, slash), index);
}

}  // namespace

Result<TriangleMesh> ReadObjMesh(std::string_view bytes, const std::string& field) {
  TriangleMesh mesh;
  LineCursor lines(bytes);
  std::string_view line;
  std::vector<std::uint32_t> polygon;
  while (lines.Next(line)) {
    const std::string where = "line " + std::to_string(lines.line_number()) + ": ";
    std::string_view rest = line, key;
    if (!NextToken(rest, key) || key[0] == '#') continue;
    if (key == "v") {
      if (MaybeError e = AppendTextVertex(rest, line, "v x y z", field, where, mesh)) return *e;
    } else if (key == "f") {
      polygon.clear();
      std::string_view token;
      while (NextToken(rest, token)) {
        std::int64_t index = 0;
        if (!ParseFaceIndex(token, index) || index == 0) {
          return InvalidArgument(field, where + "bad face index " + Quoted(token));
        }
        const auto count = static_cast<std::int64_t>(mesh.vertices.size());
        const std::int64_t zero_based = index > 0 ? index - 1 : count + index;
        if (zero_based < 0 || zero_based >= std::numeric_limits<std::uint32_t>::max()) {
          return InvalidArgument(field, where + "face index " + std::to_string(index) +
                                            " is out of range (" + std::to_string(count) +
                                            " vertices so far)");
        }
        polygon.push_back(static_cast<std::uint32_t>(zero_based));
      }
      if (polygon.size() < 3) {
        return InvalidArgument(field, where + "a face needs at least 3 vertices");
      }
      AppendFan(polygon, mesh.triangles);
    }
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (std::uint32_t i : mesh.triangles[t]) {
      if (i >= mesh.vertices.size()) {
        return InvalidArgument(field, "face index " + std::to_string(i + 1) +
                                          " exceeds the vertex count " +
                                          std::to_string(mesh.vertices.size()));
      }
    }
  }
  if (mesh.triangles.empty()) return InvalidArgument(field, "OBJ has no (non-degenerate) faces");
  return mesh;
}

}  // namespace graspd::mesh_internal

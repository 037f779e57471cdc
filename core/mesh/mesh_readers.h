#pragma once
// One reader per mesh format, behind ReadMesh. Internal to core/mesh.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/mesh/triangle_mesh.h"

namespace graspd::mesh_internal {

Result<TriangleMesh> ReadObjMesh(std::string_view bytes, const std::string& field);
Result<TriangleMesh> ReadPlyMesh(std::string_view bytes, const std::string& field);
Result<TriangleMesh> ReadStlMesh(std::string_view bytes, const std::string& field);

// Appends the fan triangulation (p0, pk, pk+1) of a polygon; triangles that
// repeat an index are dropped (degenerate by construction).
inline void AppendFan(const std::vector<std::uint32_t>& polygon,
                      std::vector<std::array<std::uint32_t, 3>>& triangles) {
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
    const std::uint32_t a = polygon[0], b = polygon[k], c = polygon[k + 1];
    if (a != b && b != c && a != c) triangles.push_back({a, b, c});
  }
}

// Parses three finite coordinates from `rest` (the text after the keyword of
// `line`) and appends them to mesh.vertices. INVALID_ARGUMENT naming `field`,
// with `where` ("line N: ") and the expected `form` (e.g. "v x y z"), for a
// missing or malformed number, a non-finite vertex or more than 2^32-1 vertices.
MaybeError AppendTextVertex(std::string_view rest, std::string_view line, const char* form,
                            const std::string& field, const std::string& where, TriangleMesh& mesh);

}  // namespace graspd::mesh_internal

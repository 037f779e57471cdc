#pragma once
// Triangle meshes read from OBJ, PLY and STL bytes. Readers never trust their
// input: every count, index and size is checked against the bytes present, and
// a malformed file yields INVALID_ARGUMENT with field "<field_prefix>" (plus
// e.g. ".line 12" or ".face 3") and a message saying what is wrong. They never
// crash and never allocate more than a small multiple of the input size, so a
// header announcing 10^12 faces is an error, not an allocation.
// Units are whatever the file uses (our data: metres); no frame change is
// applied: vertices are in the file's own frame (the part frame P).
// Thread-safe (no shared state).

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/common/result.h"

namespace graspd {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;                // p_PV, file units (m)
  std::vector<std::array<std::uint32_t, 3>> triangles;  // indices into vertices, all < size
};

enum class MeshFormat { kObj, kPly, kStl };

// OBJ: "v x y z [w]" and "f" lines with 1-based or negative (relative)
// indices in the forms i, i/t, i//n, i/t/n; polygons are fan-triangulated.
// Other statements (vt, vn, o, g, s, usemtl, mtllib, ...) are ignored.
// PLY 1.0 ascii, binary_little_endian, binary_big_endian: the "vertex" element
// (x y z of any scalar type; other properties skipped) and the "face" element's
// vertex_indices / vertex_index list (polygons fan-triangulated; other
// properties and elements skipped).
// STL: ascii ("solid ... facet ... vertex ...") and binary (80-byte header,
// uint32 count, 50-byte records); the count must match the bytes present.
// STL vertices are not merged (three per facet).
// A mesh with no triangles is INVALID_ARGUMENT. Faces that are degenerate
// (repeated index) are dropped, not errors.
Result<TriangleMesh> ReadMesh(std::string_view bytes, MeshFormat format,
                              const std::string& field_prefix = "mesh");

// From the extension (.obj / .ply / .stl, case-insensitive); otherwise
// INVALID_ARGUMENT with field = path.
Result<MeshFormat> MeshFormatFromPath(const std::string& path);

// Total surface area in squared file units (m^2).
double SurfaceArea(const TriangleMesh& mesh);

}  // namespace graspd

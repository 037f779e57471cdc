// ReadMesh dispatch, format from file name, surface area.
#include "core/mesh/triangle_mesh.h"

#include <algorithm>
#include <cctype>

#include <Eigen/Geometry>

#include "core/mesh/mesh_readers.h"

namespace graspd {

Result<TriangleMesh> ReadMesh(std::string_view bytes, MeshFormat format,
                              const std::string& field_prefix) {
  switch (format) {
    case MeshFormat::kObj:
      return mesh_internal::ReadObjMesh(bytes, field_prefix);
    case MeshFormat::kPly:
      return mesh_internal::ReadPlyMesh(bytes, field_prefix);
    case MeshFormat::kStl:
      return mesh_internal::ReadStlMesh(bytes, field_prefix);
  }
  return InvalidArgument(field_prefix, "unknown mesh format");
}

Result<MeshFormat> MeshFormatFromPath(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == "obj") return MeshFormat::kObj;
  if (ext == "ply") return MeshFormat::kPly;
  if (ext == "stl") return MeshFormat::kStl;
  return InvalidArgument(path, "unknown mesh extension (expected .obj, .ply or .stl)");
}

double SurfaceArea(const TriangleMesh& mesh) {
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    if (t[0] >= mesh.vertices.size() || t[1] >= mesh.vertices.size() ||
        t[2] >= mesh.vertices.size()) {
      continue;
    }
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

}  // namespace graspd

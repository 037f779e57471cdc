#include "sim/objects/object_set.h"

#include <algorithm>
#include <filesystem>
#include <numeric>

#include <Eigen/Eigenvalues>

#include "sim/objects/file_bytes.h"
#include "sim/objects/mass_properties.h"
#include "sim/objects/urdf_fields.h"
#include "sim/objects/visual_obj.h"

namespace graspd::sim {
namespace {

namespace fs = std::filesystem;

// A distinct, stable colour per object name for meshes without a material (so the objects of a
// pile differ in the RGB image, as real ones do).
Eigen::Vector3f ColourOfName(const std::string& name) {
  std::uint32_t h = 2166136261u;
  for (char c : name) h = (h ^ static_cast<std::uint8_t>(c)) * 16777619u;
  return Eigen::Vector3f(0.25f + 0.6f * static_cast<float>(h & 0xff) / 255.f,
                         0.25f + 0.6f * static_cast<float>((h >> 8) & 0xff) / 255.f,
                         0.25f + 0.6f * static_cast<float>((h >> 16) & 0xff) / 255.f);
}

TriangleMesh Merge(const std::vector<TriangleMesh>& parts) {
  TriangleMesh merged;
  for (const TriangleMesh& p : parts) {
    const auto base = static_cast<std::uint32_t>(merged.vertices.size());
    merged.vertices.insert(merged.vertices.end(), p.vertices.begin(), p.vertices.end());
    for (const auto& t : p.triangles)
      merged.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return merged;
}

}  // namespace

std::vector<TriangleMesh> SplitConnectedParts(const TriangleMesh& mesh) {
  std::vector<std::uint32_t> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& t : mesh.triangles) {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  std::vector<std::int64_t> part_of_root(mesh.vertices.size(), -1);
  std::vector<TriangleMesh> parts;
  std::vector<std::int64_t> new_index(mesh.vertices.size(), -1);
  for (const auto& t : mesh.triangles) {
    const std::uint32_t root = find(t[0]);
    if (part_of_root[root] < 0) {
      part_of_root[root] = static_cast<std::int64_t>(parts.size());
      parts.emplace_back();
    }
    TriangleMesh& part = parts[static_cast<std::size_t>(part_of_root[root])];
    std::array<std::uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      if (new_index[t[k]] < 0) {
        new_index[t[k]] = static_cast<std::int64_t>(part.vertices.size());
        part.vertices.push_back(mesh.vertices[t[k]]);
      }
      tri[k] = static_cast<std::uint32_t>(new_index[t[k]]);
    }
    part.triangles.push_back(tri);
  }
  return parts;
}

Result<ObjectModel> ObjectModelFromParts(std::string name, double mass_kg,
                                         std::vector<TriangleMesh> parts) {
  ObjectModel object;
  object.name = std::move(name);
  object.mass_kg = mass_kg;
  object.collision_parts = std::move(parts);
  // A piece of fewer than 4 vertices has no volume; V-HACD writes none, a hand-made file might.
  std::erase_if(object.collision_parts,
                [](const TriangleMesh& p) { return p.vertices.size() < 4; });
  if (object.collision_parts.empty() || !(mass_kg > 0)) {
    return InvalidArgument(object.name, "no convex piece with volume, or no mass");
  }
  const MassProperties mass = ConvexPiecesMassProperties(object.collision_parts, object.mass_kg);
  if (!(mass.volume_m3 > 1e-9))
    return InvalidArgument(object.name, "the collision pieces enclose no volume");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(mass.inertia_kgm2);
  Eigen::Matrix3d R_OB = eigen.eigenvectors();
  if (R_OB.determinant() < 0) R_OB.col(2) *= -1;
  object.X_OB.linear() = R_OB;
  object.X_OB.translation() = mass.center_of_mass;
  object.principal_inertia_kgm2 = eigen.eigenvalues().cwiseMax(1e-9);
  object.bounds_min_O = Eigen::Vector3d::Constant(1e9);
  object.bounds_max_O = Eigen::Vector3d::Constant(-1e9);
  for (const TriangleMesh& p : object.collision_parts) {
    for (const auto& v : p.vertices) {
      object.bounds_min_O = object.bounds_min_O.cwiseMin(v.cast<double>());
      object.bounds_max_O = object.bounds_max_O.cwiseMax(v.cast<double>());
    }
  }
  object.visual.mesh = Merge(object.collision_parts);
  object.visual.flat_rgb = ColourOfName(object.name);
  return object;
}

Result<ObjectModel> LoadObjectFolder(const std::string& folder) {
  const fs::path dir(folder);
  const fs::path urdf_path = dir / "model.urdf";
  const auto urdf_text = ReadFileBytes(urdf_path);
  if (!urdf_text) return InvalidArgument(urdf_path.string(), "cannot read the object's URDF");
  auto fields = ParseUrdfFields(*urdf_text, urdf_path.string());
  if (!fields) return fields.error();

  const fs::path collision_path = dir / fields.value().collision_mesh;
  const auto collision_bytes = ReadFileBytes(collision_path);
  if (!collision_bytes)
    return InvalidArgument(collision_path.string(), "cannot read the collision mesh");
  auto format = MeshFormatFromPath(collision_path.string());
  if (!format) return format.error();
  auto collision = ReadMesh(*collision_bytes, format.value(), collision_path.string());
  if (!collision) return collision.error();
  auto from_parts = ObjectModelFromParts(dir.filename().string(), fields.value().mass_kg,
                                         SplitConnectedParts(collision.value()));
  if (!from_parts) return InvalidArgument(collision_path.string(), from_parts.error().message);
  ObjectModel object = std::move(from_parts).value();
  object.urdf_friction = fields.value().lateral_friction;

  const fs::path visual_path = dir / fields.value().visual_mesh;
  if (!fields.value().visual_mesh.empty() && fs::exists(visual_path)) {
    auto visual = LoadVisualObj(visual_path.string(), object.visual.flat_rgb);
    if (!visual) return visual.error();
    object.visual = std::move(visual).value();
    object.has_visual_mesh = true;
  }
  return object;
}

Result<std::vector<ObjectModel>> LoadObjectSet(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return InvalidArgument("object_set", "not a folder: " + dir);
  std::vector<fs::path> folders;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_directory() && fs::exists(entry.path() / "model.urdf"))
      folders.push_back(entry.path());
  }
  std::sort(folders.begin(), folders.end());
  if (folders.empty()) {
    return InvalidArgument("object_set", "no object folder (with a model.urdf) in " + dir);
  }
  std::vector<ObjectModel> objects;
  for (const fs::path& folder : folders) {
    auto object = LoadObjectFolder(folder.string());
    if (!object) return object.error();
    objects.push_back(std::move(object).value());
  }
  return objects;
}

}  // namespace graspd::sim

#pragma once
// Object sets for the physics benchmark: a folder of object folders in the layout of
// ../shared/data/meshes/ycb — each with `model.urdf` (mass, lateral friction),
// `collision_vhacd.obj` (convex pieces, metres) and optionally the visual mesh the URDF names (+
// its .mtl and texture). This is how users bring their own parts: any folder in that layout loads.
//
// Frames: O is the object's file frame (the meshes' own coordinates). The rigid body frame B has
// its origin at the centre of mass and its axes along the principal axes of inertia; X_OB relates
// them. Mass properties: mass from the URDF; centre of mass and inertia from the collision pieces
// at uniform density, because the upstream URDFs carry one placeholder inertia (1e-3 kg m^2 on
// every axis, for 18 g and for 895 g alike), which would make light objects spin like heavy ones.
// Errors: INVALID_ARGUMENT naming the file (and "mass" / "collision" ...) for anything missing or
// malformed; nothing is thrown. Thread-safe (no shared state).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/common/result.h"
#include "core/mesh/triangle_mesh.h"
#include "sim/render/depth_renderer.h"

namespace graspd::sim {

struct ObjectModel {
  std::string name;                                        // folder name, e.g. "YcbTomatoSoupCan"
  double mass_kg = 0.0;                                    // URDF <inertial><mass>
  std::optional<double> urdf_friction;                     // URDF <lateral_friction>, when present
  std::vector<TriangleMesh> collision_parts;               // convex pieces in O (metres)
  Eigen::Isometry3d X_OB = Eigen::Isometry3d::Identity();  // body frame: COM + principal axes
  Eigen::Vector3d principal_inertia_kgm2 = Eigen::Vector3d::Zero();  // about B's axes
  Eigen::Vector3d bounds_min_O = Eigen::Vector3d::Zero(), bounds_max_O = Eigen::Vector3d::Zero();
  RenderMesh visual;  // in O: the visual mesh, or the merged collision pieces when there is none
  bool has_visual_mesh = false;
};

// Loads every sub-folder of `dir` that holds a model.urdf, sorted by name (so a seed picks the same
// objects on every machine). INVALID_ARGUMENT when `dir` is not a folder or holds no object.
Result<std::vector<ObjectModel>> LoadObjectSet(const std::string& dir);

// One object folder.
Result<ObjectModel> LoadObjectFolder(const std::string& folder);

// An object from its convex pieces (in O) and mass: mass properties, bounds, and the merged pieces
// as a flat-coloured visual mesh. INVALID_ARGUMENT naming `name` when the pieces enclose no volume.
Result<ObjectModel> ObjectModelFromParts(std::string name, double mass_kg,
                                         std::vector<TriangleMesh> parts);

// Splits a mesh into its connected components (triangles sharing vertices), each re-indexed: the
// convex pieces of a V-HACD decomposition share no vertices.
std::vector<TriangleMesh> SplitConnectedParts(const TriangleMesh& mesh);

}  // namespace graspd::sim

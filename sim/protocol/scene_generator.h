#pragma once
// Seeded scenes on the table of a PhysicsWorld (W: table top z = 0, centre at the origin), as the
// clutter-removal benchmarks of VGN and GIGA build them:
//   single  one object dropped in a uniformly random orientation from just above the table near
//           its centre, settled;
//   pile    N objects dropped one by one in random orientations into a 30 cm box of walls, the
//           walls removed, settled until at rest;
//   packed  N objects upright (their files' +z up) at random positions and yaws with no initial
//           contact, settled.
// Objects that leave the table while settling are not counted as placed. Deterministic for a
// seed (std::mt19937_64 and libstdc++'s distributions). Not thread-safe (the world is not).

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/common/result.h"
#include "sim/objects/object_set.h"
#include "sim/physics/physics_world.h"

namespace graspd::sim {

enum class SceneKind { kSingle, kPile, kPacked };

// "single" / "pile" / "packed"; INVALID_ARGUMENT naming "scene" otherwise.
Result<SceneKind> ParseSceneKind(const std::string& name);
const char* SceneKindName(SceneKind kind);

struct SceneConfig {
  SceneKind kind = SceneKind::kSingle;
  int object_count = 5;       // pile / packed; single uses 1
  double box_size_m = 0.30;   // the pile's box and the packed scene's square
  double settle_max_s = 6.0;  // simulated
};

struct PlacedScene {
  std::vector<int> handles;  // objects on the table after settling
  double settle_s = 0.0;     // simulated seconds spent settling
};

// Adds the scene's objects to `world` (which should hold none), drawing from `objects` uniformly
// with replacement. Precondition: objects non-empty, object_count >= 1.
PlacedScene GenerateScene(PhysicsWorld& world, const std::vector<ObjectModel>& objects,
                          const SceneConfig& config, std::mt19937_64& rng);

// A uniformly random rotation (Shoemake's method on the unit quaternions).
Eigen::Quaterniond RandomRotation(std::mt19937_64& rng);

struct CameraSampling {
  double min_distance_m = 0.5, max_distance_m = 0.8;
  double min_polar_deg = 0.0, max_polar_deg = 45.0;  // from the table's normal
};
MaybeError ValidateCameraSampling(const CameraSampling& c);

// A camera pose X_WC (OpenCV axes) on the hemisphere above the table centre, looking at it.
Eigen::Isometry3d SampleCameraPose(const CameraSampling& sampling, std::mt19937_64& rng);

}  // namespace graspd::sim

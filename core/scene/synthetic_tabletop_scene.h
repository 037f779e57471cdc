#pragma once
// A synthetic tabletop seen by a virtual pinhole depth camera: a finite table
// with a few primitive objects standing on it, ray-cast into an ORGANIZED
// PointCloud (one point per pixel, row-major, NaN where a ray misses) with
// colours, in the camera frame C (x right, y down, z forward, metres). The
// ground truth (table plane, object centres and boxes) comes along in C so
// tests can check a planner against it. Depth noise grows with the square of
// the range, as for stereo and structured-light sensors, and is drawn from a
// seeded generator: the same config gives the same cloud bit for bit.
// World frame W: z up, the table top at z = 0, the table centred at the origin;
// the camera sits on the -y side looking at the table centre.
// Immutable after Create(); safe to share between threads.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/cloud/point_cloud.h"
#include "core/common/geometry.h"
#include "core/common/result.h"

namespace graspd {

enum class ScenePrimitive { kBox, kCylinder, kSphere };

// One object standing on the table. Sizes are full extents in metres:
// box (x, y, z) along its yawed edges; cylinder (2r, 2r, h); sphere (2r, 2r, 2r).
struct SceneObjectSpec {
  std::string label;
  ScenePrimitive primitive = ScenePrimitive::kBox;
  Eigen::Vector2d position_W = Eigen::Vector2d::Zero();  // footprint centre on the table
  double yaw_rad = 0.0;                                  // boxes only
  Eigen::Vector3d size_m = Eigen::Vector3d::Constant(0.05);
  Rgb color{200, 60, 40};
};

// A box (tall: side grasp), a mug-like cylinder, a ball and a flat box (top
// grasp); each narrower than 0.065 m so a 0.085 m gripper with a 0.02 m margin
// fits, and at least 0.1 m apart so a 2 cm clustering keeps them apart.
std::vector<SceneObjectSpec> DefaultSceneObjects();

struct TabletopSceneConfig {
  std::uint64_t seed = 7;  // noise and dropouts
  std::uint32_t width_px = 640;
  std::uint32_t height_px = 480;
  double fx_px = 525.0, fy_px = 525.0;
  double cx_px = 319.5, cy_px = 239.5;
  double camera_distance_m = 1.0;          // camera centre to the table centre
  double camera_elevation_deg = 45.0;      // view axis below the horizontal
  Eigen::Vector2d table_size_m{1.0, 0.7};  // x (across the view), y (away from the camera)
  Rgb table_color{150, 110, 70};
  double noise_sigma_at_1m_m = 0.001;  // depth σ = this * z² (z in metres); 0 = exact
  double dropout_probability = 0.002;  // pixels that return nothing at random
  std::vector<SceneObjectSpec> objects = DefaultSceneObjects();
  std::string frame_id = "camera";
};

// INVALID_ARGUMENT naming the member ("objects[2].size_m", "fx_px") for a
// config no camera or scene can be built from: non-positive sizes or focal
// lengths, NaN, an elevation outside (0, 90], an object off the table.
MaybeError ValidateTabletopSceneConfig(const TabletopSceneConfig& config);

struct SceneObjectTruth {
  std::string label;
  ScenePrimitive primitive = ScenePrimitive::kBox;
  Eigen::Vector3d centroid_C = Eigen::Vector3d::Zero();  // of the solid, not of the points
  OrientedBox box_C;  // tight box, z of B along the table normal (up)
  std::size_t visible_points = 0;
};

struct TabletopSceneTruth {
  Plane table_C;                          // normal towards the camera
  Pose X_CW = Pose::Identity();           // world (table) frame in the camera frame
  std::vector<SceneObjectTruth> objects;  // in config order
  std::size_t table_points = 0;
};

class SyntheticTabletopScene {
 public:
  static Result<SyntheticTabletopScene> Create(const TabletopSceneConfig& config = {});

  const PointCloud& cloud() const { return cloud_; }
  const TabletopSceneTruth& truth() const { return truth_; }
  const TabletopSceneConfig& config() const { return config_; }
  // Index into config().objects of the object each pixel saw; -1 table, -2 none.
  const std::vector<int>& pixel_labels() const { return pixel_labels_; }

 private:
  SyntheticTabletopScene() = default;
  TabletopSceneConfig config_;
  PointCloud cloud_;
  TabletopSceneTruth truth_;
  std::vector<int> pixel_labels_;
};

// The camera pose in W for a config: X_WC.
Pose SceneCameraPose(const TabletopSceneConfig& config);

}  // namespace graspd

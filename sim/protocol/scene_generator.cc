#include "sim/protocol/scene_generator.h"

#include <cmath>
#include <numbers>

#include "sim/render/depth_renderer.h"

namespace graspd::sim {
namespace {

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

const ObjectModel& Pick(const std::vector<ObjectModel>& objects, std::mt19937_64& rng) {
  std::uniform_int_distribution<std::size_t> index(0, objects.size() - 1);
  return objects[index(rng)];
}

// Lowest z of the object's collision vertices under rotation R (its file frame's origin at 0).
double LowestZ(const ObjectModel& model, const Eigen::Matrix3d& R) {
  double lowest = 1e9;
  for (const TriangleMesh& part : model.collision_parts) {
    for (const auto& v : part.vertices) lowest = std::min(lowest, (R * v.cast<double>()).z());
  }
  return lowest;
}

// The pose that puts the object's centre of mass over (x, y) with its lowest point at z_bottom.
Eigen::Isometry3d PoseAbove(const ObjectModel& model, const Eigen::Matrix3d& R, double x, double y,
                            double z_bottom) {
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = R;
  const Eigen::Vector3d com_offset = R * model.X_OB.translation();
  X_WO.translation() =
      Eigen::Vector3d(x - com_offset.x(), y - com_offset.y(), z_bottom - LowestZ(model, R));
  return X_WO;
}

double HighestTop(PhysicsWorld& world) {
  double top = 0.0;
  for (int handle : world.ObjectHandles()) {
    Eigen::Vector3d lo, hi;
    world.ObjectBounds(handle, &lo, &hi);
    top = std::max(top, hi.z());
  }
  return top;
}

void PlacePile(PhysicsWorld& world, const std::vector<ObjectModel>& objects, const SceneConfig& c,
               std::mt19937_64& rng) {
  const double half = c.box_size_m / 2, wall = 0.01, height = 0.25;
  std::vector<int> walls;
  for (int side = 0; side < 4; ++side) {
    const bool along_x = side < 2;
    const double sign = side % 2 == 0 ? -1.0 : 1.0;
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.translation() = along_x ? Eigen::Vector3d(sign * (half + wall), 0, height / 2)
                                 : Eigen::Vector3d(0, sign * (half + wall), height / 2);
    const Eigen::Vector3d half_extents = along_x
                                             ? Eigen::Vector3d(wall, half + 2 * wall, height / 2)
                                             : Eigen::Vector3d(half + 2 * wall, wall, height / 2);
    walls.push_back(world.AddStaticBox(half_extents, X_WB));
  }
  for (int i = 0; i < c.object_count; ++i) {
    const ObjectModel& model = Pick(objects, rng);
    const Eigen::Matrix3d R = RandomRotation(rng).toRotationMatrix();
    const double margin = 0.06;  // keeps the dropped object's centre off the walls
    const double x = Uniform(rng, -half + margin, half - margin);
    const double y = Uniform(rng, -half + margin, half - margin);
    world.AddObject(model, PoseAbove(model, R, x, y, HighestTop(world) + 0.03));
    world.Settle(1.0);
  }
  for (int w : walls) world.RemoveStaticBox(w);
}

void PlacePacked(PhysicsWorld& world, const std::vector<ObjectModel>& objects, const SceneConfig& c,
                 std::mt19937_64& rng) {
  const double half = c.box_size_m / 2;
  for (int i = 0; i < c.object_count; ++i) {
    const ObjectModel& model = Pick(objects, rng);
    for (int attempt = 0; attempt < 50; ++attempt) {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(Uniform(rng, -std::numbers::pi, std::numbers::pi),
                                                  Eigen::Vector3d::UnitZ())
                                    .toRotationMatrix();
      const double x = Uniform(rng, -half, half), y = Uniform(rng, -half, half);
      const int handle = world.AddObject(model, PoseAbove(model, R, x, y, 0.002));
      // No initial contact with anything but the table (the object starts 2 mm above it).
      if (!world.ObjectTouchesAnything(handle)) break;
      world.RemoveObject(handle);
    }
  }
}

}  // namespace

Result<SceneKind> ParseSceneKind(const std::string& name) {
  if (name == "single") return SceneKind::kSingle;
  if (name == "pile") return SceneKind::kPile;
  if (name == "packed") return SceneKind::kPacked;
  return InvalidArgument("scene", "must be single, pile or packed (got \"" + name + "\")");
}

const char* SceneKindName(SceneKind kind) {
  switch (kind) {
    case SceneKind::kSingle:
      return "single";
    case SceneKind::kPile:
      return "pile";
    case SceneKind::kPacked:
      return "packed";
  }
  return "unknown";
}

Eigen::Quaterniond RandomRotation(std::mt19937_64& rng) {
  const double u1 = Uniform(rng, 0, 1), u2 = Uniform(rng, 0, 2 * std::numbers::pi),
               u3 = Uniform(rng, 0, 2 * std::numbers::pi);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3))
      .normalized();
}

PlacedScene GenerateScene(PhysicsWorld& world, const std::vector<ObjectModel>& objects,
                          const SceneConfig& config, std::mt19937_64& rng) {
  GRASPD_CHECK(!objects.empty() && config.object_count >= 1);
  const double start = world.time_s();
  switch (config.kind) {
    case SceneKind::kSingle: {
      const ObjectModel& model = Pick(objects, rng);
      const Eigen::Matrix3d R = RandomRotation(rng).toRotationMatrix();
      world.AddObject(
          model, PoseAbove(model, R, Uniform(rng, -0.05, 0.05), Uniform(rng, -0.05, 0.05), 0.01));
      break;
    }
    case SceneKind::kPile:
      PlacePile(world, objects, config, rng);
      break;
    case SceneKind::kPacked:
      PlacePacked(world, objects, config, rng);
      break;
  }
  world.Settle(config.settle_max_s);
  PlacedScene scene;
  scene.handles = world.ObjectHandles();
  scene.settle_s = world.time_s() - start;
  return scene;
}

MaybeError ValidateCameraSampling(const CameraSampling& c) {
  if (!(c.min_distance_m > 0.05) || !(c.max_distance_m >= c.min_distance_m) ||
      !std::isfinite(c.max_distance_m)) {
    return InvalidArgument("camera.distance_m", "needs 0.05 < min <= max, finite");
  }
  if (!(c.min_polar_deg >= 0) || !(c.max_polar_deg >= c.min_polar_deg) || !(c.max_polar_deg < 89)) {
    return InvalidArgument("camera.polar_deg", "needs 0 <= min <= max < 89");
  }
  return std::nullopt;
}

Eigen::Isometry3d SampleCameraPose(const CameraSampling& s, std::mt19937_64& rng) {
  const double r = Uniform(rng, s.min_distance_m, s.max_distance_m);
  const double polar = Uniform(rng, s.min_polar_deg, s.max_polar_deg) * std::numbers::pi / 180;
  const double azimuth = Uniform(rng, -std::numbers::pi, std::numbers::pi);
  const Eigen::Vector3d eye(r * std::sin(polar) * std::cos(azimuth),
                            r * std::sin(polar) * std::sin(azimuth), r * std::cos(polar));
  // Image "up" points away from the camera's side of the table; well defined even straight above.
  const Eigen::Vector3d up(-std::cos(azimuth), -std::sin(azimuth), 0);
  return LookAt(eye, Eigen::Vector3d::Zero(), up);
}

}  // namespace graspd::sim

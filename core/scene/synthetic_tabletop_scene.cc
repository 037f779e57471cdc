#include "core/scene/synthetic_tabletop_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>

#include <Eigen/Geometry>

#include "core/scene/ray_cast.h"

namespace graspd {
namespace {

// std::normal_distribution differs between standard libraries; Box-Muller on
// mt19937_64 (fully specified by the standard) keeps clouds identical everywhere.
class SeededNoise {
 public:
  explicit SeededNoise(std::uint64_t seed) : engine_(seed) {}
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double Gaussian() {
    const double u1 = std::max(Uniform(), 1e-300);
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

Pose ObjectPose_W(const SceneObjectSpec& o) {
  Pose X_WB = Pose::Identity();
  const double yaw = o.primitive == ScenePrimitive::kBox ? o.yaw_rad : 0.0;
  X_WB.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
  X_WB.translation() = Eigen::Vector3d(o.position_W.x(), o.position_W.y(), 0.5 * o.size_m.z());
  return X_WB;
}

std::optional<scene::Hit> IntersectObject(const scene::Ray& ray, const SceneObjectSpec& o) {
  switch (o.primitive) {
    case ScenePrimitive::kBox:
      return scene::IntersectStandingBox(ray, o.position_W, o.yaw_rad, o.size_m);
    case ScenePrimitive::kCylinder:
      return scene::IntersectUprightCylinder(ray, o.position_W, 0.5 * o.size_m.x(), o.size_m.z());
    case ScenePrimitive::kSphere: {
      const double r = 0.5 * o.size_m.x();
      return scene::IntersectSphere(ray, Eigen::Vector3d(o.position_W.x(), o.position_W.y(), r), r);
    }
  }
  return std::nullopt;
}

// Round primitives have equal extents; normalise so the truth box is exact.
SceneObjectSpec Normalised(SceneObjectSpec o) {
  if (o.primitive == ScenePrimitive::kCylinder) o.size_m.y() = o.size_m.x();
  if (o.primitive == ScenePrimitive::kSphere) o.size_m = Eigen::Vector3d::Constant(o.size_m.x());
  return o;
}

Rgb Shade(const Rgb& c, double cos_incidence) {
  const double k = 0.35 + 0.65 * std::clamp(cos_incidence, 0.0, 1.0);
  auto s = [k](std::uint8_t v) { return static_cast<std::uint8_t>(std::lround(v * k)); };
  return Rgb{s(c.r), s(c.g), s(c.b)};
}

}  // namespace

std::vector<SceneObjectSpec> DefaultSceneObjects() {
  return {
      {"box", ScenePrimitive::kBox, {-0.25, 0.05}, 0.3, {0.05, 0.07, 0.12}, {40, 90, 200}},
      {"mug", ScenePrimitive::kCylinder, {-0.05, 0.10}, 0.0, {0.07, 0.07, 0.10}, {220, 220, 210}},
      {"ball", ScenePrimitive::kSphere, {0.12, -0.06}, 0.0, {0.06, 0.06, 0.06}, {230, 140, 20}},
      {"flat_box", ScenePrimitive::kBox, {0.28, 0.08}, -0.4, {0.06, 0.09, 0.035}, {60, 170, 70}},
  };
}

Pose SceneCameraPose(const TabletopSceneConfig& config) {
  const double elev = config.camera_elevation_deg * std::numbers::pi / 180.0;
  const Eigen::Vector3d forward(0.0, std::cos(elev), -std::sin(elev));
  const Eigen::Vector3d right = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d down = forward.cross(right);
  Pose X_WC = Pose::Identity();
  X_WC.linear().col(0) = right;
  X_WC.linear().col(1) = down;
  X_WC.linear().col(2) = forward;
  X_WC.translation() = -config.camera_distance_m * forward;
  return X_WC;
}

Result<SyntheticTabletopScene> SyntheticTabletopScene::Create(const TabletopSceneConfig& config) {
  if (MaybeError err = ValidateTabletopSceneConfig(config)) return *err;
  SyntheticTabletopScene s;
  s.config_ = config;
  std::vector<SceneObjectSpec> objects;
  for (const auto& o : config.objects) objects.push_back(Normalised(o));

  const Pose X_WC = SceneCameraPose(config);
  const Pose X_CW = X_WC.inverse();
  const std::size_t n = static_cast<std::size_t>(config.width_px) * config.height_px;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  PointCloud& cloud = s.cloud_;
  cloud.width = config.width_px;
  cloud.height = config.height_px;
  cloud.frame_id = config.frame_id;
  cloud.points.assign(n, Eigen::Vector3f::Constant(nan));
  cloud.colors.assign(n, Rgb{});
  s.pixel_labels_.assign(n, -2);
  s.truth_.objects.resize(objects.size());

  SeededNoise noise(config.seed);
  const Eigen::Vector2d table_half = 0.5 * config.table_size_m;
  for (std::uint32_t v = 0; v < config.height_px; ++v) {
    for (std::uint32_t u = 0; u < config.width_px; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * config.width_px + u;
      // Draw both numbers for every pixel so one pixel's outcome never shifts
      // another's noise.
      const double drop = noise.Uniform();
      const double gauss = noise.Gaussian();
      // With d_C's z = 1 the ray parameter t is the depth z_C.
      const Eigen::Vector3d d_C((u - config.cx_px) / config.fx_px,
                                (v - config.cy_px) / config.fy_px, 1.0);
      const scene::Ray ray{X_WC.translation(), X_WC.linear() * d_C};
      std::optional<scene::Hit> best =
          scene::IntersectTableTop(ray, Eigen::Vector2d::Zero(), table_half, 0.0);
      int label = best ? -1 : -2;
      for (std::size_t k = 0; k < objects.size(); ++k) {
        std::optional<scene::Hit> hit = IntersectObject(ray, objects[k]);
        if (hit && (!best || hit->t < best->t)) {
          best = hit;
          label = static_cast<int>(k);
        }
      }
      if (!best || drop < config.dropout_probability) continue;
      const double z = best->t;
      const double z_noisy = z + config.noise_sigma_at_1m_m * z * z * gauss;
      cloud.points[i] = (d_C * z_noisy).cast<float>();
      const double cos_inc = -best->normal_W.dot(ray.direction_W.normalized());
      const Rgb base = label >= 0 ? objects[label].color : config.table_color;
      cloud.colors[i] = Shade(base, cos_inc);
      s.pixel_labels_[i] = label;
      if (label >= 0) {
        ++s.truth_.objects[label].visible_points;
      } else {
        ++s.truth_.table_points;
      }
    }
  }

  s.truth_.X_CW = X_CW;
  s.truth_.table_C.normal = X_CW.linear() * Eigen::Vector3d::UnitZ();
  s.truth_.table_C.d = -s.truth_.table_C.normal.dot(X_CW.translation());
  for (std::size_t k = 0; k < objects.size(); ++k) {
    SceneObjectTruth& t = s.truth_.objects[k];
    t.label = objects[k].label;
    t.primitive = objects[k].primitive;
    t.box_C.X_FB = X_CW * ObjectPose_W(objects[k]);
    t.box_C.size_m = objects[k].size_m;
    t.centroid_C = t.box_C.X_FB.translation();
  }
  return s;
}

}  // namespace graspd

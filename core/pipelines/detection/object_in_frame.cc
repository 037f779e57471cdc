#include "core/pipelines/detection/object_in_frame.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/mesh/point_kd_tree.h"
#include "core/segmentation/voxel_downsampler.h"

namespace graspd::internal {
namespace {

// The one support-plane search of pipeline B: the scene's plane and each
// object's local support alike.
SupportPlaneConfig PlaneSearch(const DetectionPlannerConfig& config,
                               const std::optional<Eigen::Vector3d>& gravity_C) {
  SupportPlaneConfig search;
  search.distance_threshold_m = config.plane_distance_m;
  search.max_tilt_deg = config.plane_max_tilt_deg;
  if (gravity_C) search.gravity = gravity_C->normalized();
  return search;
}

// The scene's finite points on the scene voxel grid: its obstacles, and what
// its support plane is fitted to.
SampledPoints SceneSample(const PointCloud& organized, const DetectionPlannerConfig& config) {
  SampledPoints finite;
  finite.reserve(organized.size() / 2);
  for (std::size_t i = 0; i < organized.size(); ++i) {
    if (IsFinite(organized.points[i]))
      finite.push_back(organized.points[i], static_cast<std::uint32_t>(i));
  }
  return VoxelDownsample(finite, static_cast<float>(config.scene_voxel_m)).points;
}

// The surface the detected object stands on, seen just below it: the image
// rows from three quarters down the box to three quarters of a box height
// below it, half a box width to either side. There the table dominates the
// wall behind the object and the object itself. With gravity the plane must
// be within config.plane_max_tilt_deg of level. std::nullopt when too few points.
std::optional<Plane> LocalSupportPlane(const PointCloud& organized, const ImageBox& box,
                                       const std::optional<Eigen::Vector3d>& gravity_C,
                                       const DetectionPlannerConfig& config) {
  const int w = static_cast<int>(organized.width), h = static_cast<int>(organized.height);
  const int u0 = std::max(0, box.x - box.width / 2);
  const int u1 = std::min(w, box.x + box.width + box.width / 2);
  const int v0 = std::max(0, box.y + 3 * box.height / 4);
  const int v1 = std::min(h, box.y + box.height + 3 * box.height / 4);
  SampledPoints region;
  for (int v = v0; v < v1; ++v) {
    for (int u = u0; u < u1; ++u) {
      const auto i = static_cast<std::uint32_t>(v * w + u);
      if (IsFinite(organized.points[i])) region.push_back(organized.points[i], i);
    }
  }
  if (region.size() < 50) return std::nullopt;
  std::optional<SupportPlaneResult> plane =
      EstimateSupportPlane(region, PlaneSearch(config, gravity_C), Eigen::Vector3d::Zero());
  if (!plane || plane->inliers.size() < region.size() / 4) return std::nullopt;
  return plane->plane;
}

// The points of a detection box that can be the detected object: not the
// support plane or beyond it, and within the depth band around the box centre.
void KeepForeground(LabelledCloud& object, const std::optional<Plane>& plane,
                    const DetectionPlannerConfig& config, std::uint32_t image_width) {
  const ImageBox& b = object.detection.box;
  std::vector<float> central;
  for (std::size_t i = 0; i < object.cloud.size(); ++i) {
    const int u = static_cast<int>(object.pixel_indices[i] % image_width);
    const int v = static_cast<int>(object.pixel_indices[i] / image_width);
    if (3 * (u - b.x) >= b.width && 3 * (u - b.x) < 2 * b.width && 3 * (v - b.y) >= b.height &&
        3 * (v - b.y) < 2 * b.height) {
      central.push_back(object.cloud.points[i].z());
    }
  }
  float z_mid = std::numeric_limits<float>::quiet_NaN();
  if (!central.empty() && config.foreground_depth_band_m > 0) {
    auto mid = central.begin() + static_cast<std::ptrdiff_t>(central.size() / 2);
    std::nth_element(central.begin(), mid, central.end());
    z_mid = *mid;
  }
  PointCloud kept;
  std::vector<std::uint32_t> pixels;
  for (std::size_t i = 0; i < object.cloud.size(); ++i) {
    const Eigen::Vector3f& p = object.cloud.points[i];
    if (plane && plane->SignedDistance(p.cast<double>()) < config.support_clearance_m) continue;
    if (std::isfinite(z_mid) && std::abs(p.z() - z_mid) > config.foreground_depth_band_m) continue;
    kept.points.push_back(p);
    if (object.cloud.has_colors()) kept.colors.push_back(object.cloud.colors[i]);
    pixels.push_back(object.pixel_indices[i]);
  }
  kept.width = static_cast<std::uint32_t>(kept.points.size());
  kept.frame_id = object.cloud.frame_id;
  object.cloud = std::move(kept);
  object.pixel_indices = std::move(pixels);
}

}  // namespace

DetectionScene PrepareScene(const RgbdImages& images, const DetectionPlannerConfig& config,
                            const std::optional<Eigen::Vector3d>& gravity_C) {
  DetectionScene scene;
  scene.organized = BackProjectRgbd(images);
  SampledPoints sampled = SceneSample(scene.organized, config);
  scene.plane =
      EstimateSupportPlane(sampled, PlaneSearch(config, gravity_C), Eigen::Vector3d::Zero());
  scene.obstacles = PointCloud::Unorganized(std::move(sampled.points), "");
  return scene;
}

std::optional<Plane> ScenePlane(const PointCloud& organized, const DetectionPlannerConfig& config,
                                const std::optional<Eigen::Vector3d>& gravity_C) {
  std::optional<SupportPlaneResult> plane = EstimateSupportPlane(
      SceneSample(organized, config), PlaneSearch(config, gravity_C), Eigen::Vector3d::Zero());
  if (!plane) return std::nullopt;
  return plane->plane;
}

// A single view sees half of a round object, and the jaws' contacts at its
// silhouette have normals across the closing axis. When the segmentation
// fitted a cylinder or a sphere, the grasps are sampled on the fitted surface
// over the observed extent (points every `step_m`), which is the geometry the
// class-aware segmentation is for; other segments are used as observed.
PointCloud CompletedSurface(const ObjectSegment& segment, const std::optional<Plane>& support,
                            double step_m) {
  std::vector<Eigen::Vector3f> surface;
  if (segment.cylinder && segment.cylinder->radius_m > 0) {
    CylinderModel c = *segment.cylinder;
    Eigen::Vector3d axis = c.axis_F.normalized();
    // A cylinder nearly upright on the support, or whose points rise higher
    // above it than they spread across the view, stands on it: its axis is the
    // plane's normal (a few hundred noisy points tilt or topple the fitted one).
    bool standing = support && std::abs(axis.dot(support->normal)) > std::cos(M_PI / 6);
    if (support && !standing) {
      const Eigen::Vector3d n = support->normal;
      double h_lo = 1e9, h_hi = -1e9, w_lo = 1e9, w_hi = -1e9;
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const Eigen::Vector3f& p : segment.points.points) centroid += p.cast<double>();
      centroid /= static_cast<double>(segment.points.size());
      const Eigen::Vector3d side = n.cross(centroid).normalized();  // across the view ray
      for (const Eigen::Vector3f& p : segment.points.points) {
        h_lo = std::min(h_lo, n.dot(p.cast<double>()));
        h_hi = std::max(h_hi, n.dot(p.cast<double>()));
        w_lo = std::min(w_lo, side.dot(p.cast<double>()));
        w_hi = std::max(w_hi, side.dot(p.cast<double>()));
      }
      standing = h_hi - h_lo > 1.5 * (w_hi - w_lo);
    }
    if (standing) axis = support->normal;
    double lo = 1e9, hi = -1e9;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3f& p : segment.points.points) {
      const double t = axis.dot(p.cast<double>() - c.point_on_axis_F);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
      mean += p.cast<double>();
    }
    mean /= static_cast<double>(segment.points.size());
    // RANSAC on a few hundred noisy points of a half-seen cylinder can fit one
    // far wider than the object; the visible chord bounds the radius. Then the
    // axis lies one radius behind the front surface, mid-chord (camera at the origin).
    const Eigen::Vector3d view = (mean - axis * axis.dot(mean)).normalized();
    const Eigen::Vector3d across = axis.cross(view).normalized();
    double a_lo = 1e9, a_hi = -1e9, front = 1e9;
    for (const Eigen::Vector3f& p : segment.points.points) {
      a_lo = std::min(a_lo, across.dot(p.cast<double>()));
      a_hi = std::max(a_hi, across.dot(p.cast<double>()));
      front = std::min(front, view.dot(p.cast<double>()));
    }
    double chord_radius = 0.5 * (a_hi - a_lo);
    if (chord_radius > 0 && (standing || !(c.radius_m <= 1.3 * chord_radius))) {
      if (standing) chord_radius = std::min(chord_radius, c.radius_m);
      c.radius_m = chord_radius;
      c.point_on_axis_F =
          0.5 * (a_lo + a_hi) * across + (front + chord_radius) * view + axis.dot(mean) * axis;
      lo = 1e9;
      hi = -1e9;
      for (const Eigen::Vector3f& p : segment.points.points) {
        const double t = axis.dot(p.cast<double>() - c.point_on_axis_F);
        lo = std::min(lo, t);
        hi = std::max(hi, t);
      }
    }
    const Eigen::Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
    const int around = std::max(12, static_cast<int>(2 * M_PI * c.radius_m / step_m));
    for (double t = lo; t <= hi; t += step_m) {
      for (int k = 0; k < around; ++k) {
        const double a = 2 * M_PI * k / around;
        surface.push_back(
            (c.point_on_axis_F + t * axis + c.radius_m * (std::cos(a) * e1 + std::sin(a) * e2))
                .cast<float>());
      }
    }
  } else if (segment.sphere && segment.sphere->radius_m > 0) {
    const SphereModel& sp = *segment.sphere;
    const int rings = std::max(6, static_cast<int>(M_PI * sp.radius_m / step_m));
    for (int i = 0; i <= rings; ++i) {
      const double polar = M_PI * i / rings;
      const int around =
          std::max(1, static_cast<int>(2 * M_PI * sp.radius_m * std::sin(polar) / step_m));
      for (int k = 0; k < around; ++k) {
        const double a = 2 * M_PI * k / around;
        const Eigen::Vector3d d(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a),
                                std::cos(polar));
        surface.push_back((sp.center_F + sp.radius_m * d).cast<float>());
      }
    }
  }
  if (surface.empty()) return segment.points;
  return PointCloud::Unorganized(std::move(surface), segment.points.frame_id);
}

// The scene without the object's own surface: those points are what the hand
// closes on, not obstacles.
PointCloud ObstaclesAround(const PointCloud& scene, const PointCloud& object, float exclusion_m) {
  const PointKdTree tree(object.points);
  std::vector<Eigen::Vector3f> kept;
  kept.reserve(scene.size());
  for (const Eigen::Vector3f& p : scene.points) {
    if (!tree.AnyWithin(p, exclusion_m)) kept.push_back(p);
  }
  return PointCloud::Unorganized(std::move(kept), scene.frame_id);
}

Result<ObjectInFrame> CutObjectInFrame(const PointCloud& organized,
                                       const std::function<std::optional<Plane>()>& scene_support,
                                       const Detection& detection, std::uint32_t id,
                                       const std::optional<Eigen::Vector3d>& gravity_C,
                                       const DetectionPlannerConfig& config,
                                       const std::string& field) {
  Result<LabelledCloud> cut = CutLabelledCloud(organized, detection, id, field);
  if (!cut.ok()) return cut.error();
  ObjectInFrame object{std::move(cut).value(), std::nullopt};
  object.support = LocalSupportPlane(organized, detection.box, gravity_C, config);
  if (!object.support) object.support = scene_support();
  KeepForeground(object.labelled, object.support, config, organized.width);
  return object;
}

SegmentationContext ContextFor(const std::optional<Plane>& support,
                               const std::optional<Eigen::Vector3d>& gravity_C) {
  SegmentationContext context;
  if (gravity_C) {
    context.up_F = -gravity_C->normalized();
  } else if (support) {
    context.up_F = support->normal;
  }
  context.support_plane_F = support;
  return context;
}

}  // namespace graspd::internal

#pragma once
// A pinhole depth + RGB camera ray-cast (Embree 3, kept out of this header) over rigid bodies,
// with a structured-light sensor model (sensor_noise.h).
// Frames: W world, B a body's frame, C the camera (OpenCV: +z forward along the optical axis,
// +x right, +y down). Units: metres, pixels. Pixel (u, v) = (column, row) has its centre at
// integer coordinates: its ray is p_C = ((u - cx) / fx, (v - cy) / fy, 1) (as cv::projectPoints).
// Thread safety: one thread owns a renderer; AddBody / SetPose / SetVisible / Render must not run
// concurrently with each other (Render commits pending pose changes). Render itself deals rows of
// 4x4-pixel tiles out to `threads` std::threads. Bad input (ids out of range, non-finite poses, bad
// cameras, an invalid SensorNoiseModel, malformed meshes) is a caller bug and aborts through
// GRASPD_CHECK_MSG.

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/mesh/triangle_mesh.h"
#include "sim/render/sensor_noise.h"

namespace graspd::sim {

// Pinhole intrinsics, pixels. Requires width, height, fx, fy > 0; no lens distortion.
struct PinholeCamera {
  int width_px = 640;
  int height_px = 480;
  double fx_px = 540.0, fy_px = 540.0, cx_px = 320.0, cy_px = 240.0;
};

// Row-major, 3 bytes per pixel (R, G, B); row 0 is the top of the image (OBJ v = 1).
struct Texture {
  int width_px = 0, height_px = 0;
  std::vector<std::uint8_t> rgb;  // size width_px * height_px * 3
};

// One rigid body's visual surface, in its body frame B (metres). Triangles render two-sided.
struct RenderMesh {
  TriangleMesh mesh;
  Eigen::Vector3f flat_rgb{0.6f, 0.6f, 0.6f};  // colour in [0,1] when there is no texture
  std::vector<Eigen::Vector2f> corner_uv;      // empty, or 3 per triangle (OBJ vt, v up)
  std::shared_ptr<const Texture> texture;      // null = flat_rgb
};

struct RenderedFrame {
  int width_px = 0, height_px = 0;
  // Row-major; z along the optical axis (not ray length); NaN = no return.
  std::vector<float> depth_m;
  // 3 bytes per pixel, row-major; the ideal hit's colour (the RGB camera has no dropouts), Lambert
  // shaded with a light at the camera; background = a fixed dark grey (kBackgroundGrey).
  std::vector<std::uint8_t> rgb;
  std::vector<std::int32_t> body_id;  // body hit by the ideal ray (-1 = none), even where dropped
};

inline constexpr std::uint8_t kBackgroundGrey = 40;

class DepthRenderer {
 public:
  DepthRenderer();
  ~DepthRenderer();
  DepthRenderer(const DepthRenderer&) = delete;
  DepthRenderer& operator=(const DepthRenderer&) = delete;

  // Returns the new body's id: 0, 1, 2, ... in call order. Pose identity, visible. An empty mesh
  // is allowed and renders nothing. Aborts on indices out of range, non-finite vertices, a
  // corner_uv that is neither empty nor 3 per triangle, or a texture whose size is inconsistent.
  int AddBody(RenderMesh mesh);
  // World pose of the body (cheap: updates an Embree instance transform, committed at Render).
  void SetPose(int body_id, const Eigen::Isometry3d& X_WB);
  void SetVisible(int body_id, bool visible);
  int body_count() const;

  // Renders from camera pose X_WC. Deterministic: the same bodies, poses, camera, noise and seed
  // give a bit-identical frame for any `threads` >= 1 (noise is drawn per pixel from a
  // counter-based RNG keyed by (seed, pixel index)). A non-ideal model is applied per pixel as:
  // ideal hit -> range -> incidence -> projector shadow -> axial Gaussian noise -> quantization.
  RenderedFrame Render(const PinholeCamera& camera, const Eigen::Isometry3d& X_WC,
                       const SensorNoiseModel& noise, std::uint64_t seed, int threads = 2) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Camera pose looking from eye_W at target_W, with image "up" (-y_C) as close as possible to
// up_W. Aborts when eye_W == target_W or up_W is parallel to the viewing direction.
Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                         const Eigen::Vector3d& up_W = Eigen::Vector3d::UnitZ());

}  // namespace graspd::sim

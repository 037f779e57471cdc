#include "sim/render/depth_renderer.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <string>
#include <thread>
#include <utility>

#include "core/common/check.h"
#include "sim/render/embree_check.h"

namespace graspd::sim {
namespace {

// Shadow rays start this far off the surface (along the normal, towards the camera) so they do
// not hit the surface they leave; far below the sensor's millimetre noise.
constexpr float kShadowRayOffset_m = 1e-4f;
constexpr int kTileSize = 4;      // 4x4 pixels = one RTCRayHit16 packet
constexpr float kAmbient = 0.3f;  // Lambert shading: ambient + (1 - ambient) * cos(incidence)

bool IsRigid(const Eigen::Isometry3d& X) {
  if (!X.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = X.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0.0;
}

std::uint8_t ToByte(float value01) {
  return static_cast<std::uint8_t>(std::clamp(value01, 0.0f, 1.0f) * 255.0f + 0.5f);
}

// The sensor's depth for an accepted return at ideal depth z_m: axial noise, then quantization.
float NoisyDepth(const SensorNoiseModel& noise, double fx_px, float z_m, std::uint64_t seed,
                 std::size_t pixel) {
  const double noisy_z_m = z_m + AxialSigma(noise, z_m) * StandardNormalAt(seed, pixel);
  return static_cast<float>(QuantizeDepth(noise, fx_px, noisy_z_m));
}

}  // namespace

struct DepthRenderer::Impl {
  struct Body {
    RenderMesh visual;
    std::vector<Eigen::Vector3f> normal_B;  // unit face normals (zero for degenerate faces)
    RTCScene scene = nullptr;               // null for an empty mesh
    RTCGeometry instance = nullptr;
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    bool visible = true;

    // Colour in [0,1] of triangle `tri` at Embree barycentrics (u, v).
    Eigen::Vector3f Albedo(unsigned tri, float u, float v) const {
      if (!visual.texture || visual.corner_uv.empty()) return visual.flat_rgb;
      const Eigen::Vector2f* uv = &visual.corner_uv[3 * std::size_t{tri}];
      Eigen::Vector2f st = (1.0f - u - v) * uv[0] + u * uv[1] + v * uv[2];
      st -= Eigen::Vector2f(std::floor(st.x()), std::floor(st.y()));  // OBJ textures repeat
      const Texture& tex = *visual.texture;
      // Nearest texel; OBJ v points up, texture rows go down.
      const int col = std::min(static_cast<int>(st.x() * tex.width_px), tex.width_px - 1);
      const int row =
          std::min(static_cast<int>((1.0f - st.y()) * tex.height_px), tex.height_px - 1);
      const std::uint8_t* texel = &tex.rgb[3 * (std::size_t(row) * tex.width_px + col)];
      return Eigen::Vector3f(texel[0], texel[1], texel[2]) / 255.0f;
    }
  };

  RTCDevice device = nullptr;
  RTCScene top = nullptr;  // one instance per non-empty body, geometry id = body id
  std::vector<Body> bodies;
  mutable bool needs_commit = true;

  void CheckBodyId(int body_id) const {
    GRASPD_CHECK_MSG(body_id >= 0 && body_id < static_cast<int>(bodies.size()),
                     "DepthRenderer: body_id out of range");
  }
  void CommitIfNeeded() const {
    if (!needs_commit) return;
    rtcCommitScene(top);
    internal::CheckEmbree(device, "rtcCommitScene");
    needs_commit = false;
  }
  void RenderTileRows(const PinholeCamera& camera, const Eigen::Isometry3d& X_WC,
                      const SensorNoiseModel& noise, std::uint64_t seed, int first_tile_row,
                      int tile_row_stride, RenderedFrame& frame) const;
};

DepthRenderer::DepthRenderer() : impl_(std::make_unique<Impl>()) {
  impl_->device = internal::NewCheckedEmbreeDevice();
  impl_->top = rtcNewScene(impl_->device);
  internal::CheckEmbree(impl_->device, "rtcNewScene");
  // Poses change every frame: a fast top-level rebuild over a handful of instances.
  rtcSetSceneBuildQuality(impl_->top, RTC_BUILD_QUALITY_LOW);
  rtcSetSceneFlags(impl_->top, RTC_SCENE_FLAG_NONE);
}

DepthRenderer::~DepthRenderer() {
  for (Impl::Body& body : impl_->bodies) {
    if (body.instance) rtcReleaseGeometry(body.instance);
    if (body.scene) rtcReleaseScene(body.scene);
  }
  rtcReleaseScene(impl_->top);
  rtcReleaseDevice(impl_->device);
}

int DepthRenderer::AddBody(RenderMesh mesh) {
  const TriangleMesh& tm = mesh.mesh;
  for (const Eigen::Vector3f& p : tm.vertices) {
    GRASPD_CHECK_MSG(p.allFinite(), "AddBody: non-finite vertex");
  }
  for (const auto& t : tm.triangles) {
    GRASPD_CHECK_MSG(
        t[0] < tm.vertices.size() && t[1] < tm.vertices.size() && t[2] < tm.vertices.size(),
        "AddBody: triangle index out of range");
  }
  GRASPD_CHECK_MSG(mesh.corner_uv.empty() || mesh.corner_uv.size() == 3 * tm.triangles.size(),
                   "AddBody: corner_uv must be empty or 3 per triangle");
  if (mesh.texture) {
    const Texture& tex = *mesh.texture;
    GRASPD_CHECK_MSG(tex.width_px > 0 && tex.height_px > 0 &&
                         tex.rgb.size() == 3 * std::size_t(tex.width_px) * tex.height_px,
                     "AddBody: texture size inconsistent");
  }

  const int body_id = static_cast<int>(impl_->bodies.size());
  Impl::Body body;
  body.normal_B.reserve(tm.triangles.size());
  for (const auto& t : tm.triangles) {
    const Eigen::Vector3f n =
        (tm.vertices[t[1]] - tm.vertices[t[0]]).cross(tm.vertices[t[2]] - tm.vertices[t[0]]);
    const float norm = n.norm();
    body.normal_B.push_back(norm > 0.0f ? Eigen::Vector3f(n / norm) : Eigen::Vector3f::Zero());
  }
  if (!tm.triangles.empty()) {
    RTCDevice device = impl_->device;
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    internal::CheckEmbree(device, "rtcNewGeometry(TRIANGLE)");
    // Embree's own buffers (not shared ones) take care of the padding its SIMD loads need.
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), tm.vertices.size()));
    auto* indices = static_cast<std::uint32_t*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(std::uint32_t), tm.triangles.size()));
    GRASPD_CHECK(vertices != nullptr && indices != nullptr);
    for (std::size_t i = 0; i < tm.vertices.size(); ++i) {
      std::memcpy(vertices + 3 * i, tm.vertices[i].data(), 3 * sizeof(float));
    }
    for (std::size_t i = 0; i < tm.triangles.size(); ++i) {
      std::memcpy(indices + 3 * i, tm.triangles[i].data(), 3 * sizeof(std::uint32_t));
    }
    rtcCommitGeometry(geometry);
    body.scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(body.scene, RTC_BUILD_QUALITY_HIGH);  // built once, traced often
    rtcSetSceneFlags(body.scene, RTC_SCENE_FLAG_NONE);
    rtcAttachGeometry(body.scene, geometry);
    rtcReleaseGeometry(geometry);  // the scene holds it
    rtcCommitScene(body.scene);
    internal::CheckEmbree(device, "body scene");

    body.instance = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(body.instance, body.scene);
    rtcAttachGeometryByID(impl_->top, body.instance, static_cast<unsigned>(body_id));
    internal::CheckEmbree(device, "body instance");
  }
  body.visual = std::move(mesh);
  impl_->bodies.push_back(std::move(body));
  SetPose(body_id, Eigen::Isometry3d::Identity());
  return body_id;
}

void DepthRenderer::SetPose(int body_id, const Eigen::Isometry3d& X_WB) {
  impl_->CheckBodyId(body_id);
  GRASPD_CHECK_MSG(IsRigid(X_WB), "SetPose: X_WB is not a finite rigid transform");
  Impl::Body& body = impl_->bodies[static_cast<std::size_t>(body_id)];
  body.X_WB = X_WB;
  if (!body.instance) return;
  const Eigen::Matrix<float, 3, 4> xfm = X_WB.matrix().topRows<3>().cast<float>();  // col-major
  rtcSetGeometryTransform(body.instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm.data());
  rtcCommitGeometry(body.instance);
  impl_->needs_commit = true;
}

void DepthRenderer::SetVisible(int body_id, bool visible) {
  impl_->CheckBodyId(body_id);
  Impl::Body& body = impl_->bodies[static_cast<std::size_t>(body_id)];
  if (body.visible == visible) return;
  body.visible = visible;
  if (!body.instance) return;
  if (visible) {
    rtcEnableGeometry(body.instance);
  } else {
    rtcDisableGeometry(body.instance);
  }
  impl_->needs_commit = true;
}

int DepthRenderer::body_count() const { return static_cast<int>(impl_->bodies.size()); }

RenderedFrame DepthRenderer::Render(const PinholeCamera& camera, const Eigen::Isometry3d& X_WC,
                                    const SensorNoiseModel& noise, std::uint64_t seed,
                                    int threads) const {
  GRASPD_CHECK_MSG(camera.width_px > 0 && camera.height_px > 0,
                   "Render: camera size must be positive");
  GRASPD_CHECK_MSG(std::isfinite(camera.fx_px) && std::isfinite(camera.fy_px) &&
                       camera.fx_px > 0.0 && camera.fy_px > 0.0,
                   "Render: camera focal lengths must be finite and positive");
  GRASPD_CHECK_MSG(std::isfinite(camera.cx_px) && std::isfinite(camera.cy_px),
                   "Render: camera principal point must be finite");
  GRASPD_CHECK_MSG(IsRigid(X_WC), "Render: X_WC is not a finite rigid transform");
  GRASPD_CHECK_MSG(threads >= 1, "Render: threads must be >= 1");
  if (const MaybeError error = ValidateSensorNoise(noise)) {
    const std::string message = "Render: " + error->ToString();
    GRASPD_CHECK_MSG(!error, message.c_str());
  }
  impl_->CommitIfNeeded();

  RenderedFrame frame;
  frame.width_px = camera.width_px;
  frame.height_px = camera.height_px;
  const std::size_t pixels = std::size_t(camera.width_px) * camera.height_px;
  frame.depth_m.assign(pixels, std::numeric_limits<float>::quiet_NaN());
  frame.rgb.assign(3 * pixels, kBackgroundGrey);
  frame.body_id.assign(pixels, -1);

  // Tile rows are dealt out round-robin, which balances the load better than halves of the image
  // (objects cluster in the middle); the frame does not depend on the split.
  const int tile_rows = (camera.height_px + kTileSize - 1) / kTileSize;
  const int workers = std::min(threads, tile_rows);
  if (workers == 1) {
    impl_->RenderTileRows(camera, X_WC, noise, seed, 0, 1, frame);
    return frame;
  }
  std::vector<std::thread> pool;
  pool.reserve(std::size_t(workers));
  for (int w = 0; w < workers; ++w) {
    pool.emplace_back(
        [&, w] { impl_->RenderTileRows(camera, X_WC, noise, seed, w, workers, frame); });
  }
  for (std::thread& t : pool) t.join();
  return frame;
}

// Traces tile rows first_tile_row, first_tile_row + stride, ... into `frame` (each pixel is
// written by exactly one thread). Every 4x4 tile is one coherent 16-ray packet; the shadow rays
// of its surviving returns are a second packet.
void DepthRenderer::Impl::RenderTileRows(const PinholeCamera& camera, const Eigen::Isometry3d& X_WC,
                                         const SensorNoiseModel& noise, std::uint64_t seed,
                                         int first_tile_row, int tile_row_stride,
                                         RenderedFrame& frame) const {
  constexpr int kLanes = kTileSize * kTileSize;
  const Eigen::Matrix3f R_WC = X_WC.linear().cast<float>();
  const Eigen::Vector3f p_WC = X_WC.translation().cast<float>();
  const Eigen::Vector3f p_WProjector =
      (X_WC * Eigen::Vector3d(noise.baseline_m, 0.0, 0.0)).cast<float>();
  std::vector<Eigen::Matrix3f> R_WB(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) R_WB[i] = bodies[i].X_WB.linear().cast<float>();
  const float cos_max_incidence =
      static_cast<float>(std::cos(noise.max_incidence_deg * std::numbers::pi / 180.0));

  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // neighbouring pixels' rays
  // Not COHERENT: with that hint, rtcOccluded16 on these shadow packets (one origin per lane)
  // never returned in Embree 3.13.5 (Debian, AVX-512). Primary rays share one origin, and the
  // hint makes them ~20% faster.
  RTCIntersectContext shadow_context;
  rtcInitIntersectContext(&shadow_context);

  const int width = camera.width_px, height = camera.height_px;
  // Normalized image coordinates of every column and row, once (no divisions per pixel).
  std::vector<float> x_C(static_cast<std::size_t>(width));
  std::vector<float> y_C(static_cast<std::size_t>(height));
  for (int col = 0; col < width; ++col) x_C[col] = float((col - camera.cx_px) / camera.fx_px);
  for (int row = 0; row < height; ++row) y_C[row] = float((row - camera.cy_px) / camera.fy_px);
  alignas(64) RTCRayHit16 primary;
  alignas(64) RTCRay16 shadow;
  alignas(64) int primary_valid[kLanes];
  alignas(64) int shadow_valid[kLanes];
  std::size_t lane_pixel[kLanes];
  float lane_z_m[kLanes];

  for (int tile_row = first_tile_row; tile_row * kTileSize < height; tile_row += tile_row_stride) {
    for (int tile_col = 0; tile_col * kTileSize < width; ++tile_col) {
      for (int k = 0; k < kLanes; ++k) {
        const int col = tile_col * kTileSize + k % kTileSize;
        const int row = tile_row * kTileSize + k / kTileSize;
        primary_valid[k] = (col < width && row < height) ? -1 : 0;
        lane_pixel[k] = std::size_t(row) * width + col;
        // Direction with z_C = 1, so the hit distance t is the depth z directly.
        const Eigen::Vector3f d_W =
            primary_valid[k] ? Eigen::Vector3f(R_WC * Eigen::Vector3f(x_C[col], y_C[row], 1.0f))
                             : Eigen::Vector3f::UnitZ();
        primary.ray.org_x[k] = p_WC.x();
        primary.ray.org_y[k] = p_WC.y();
        primary.ray.org_z[k] = p_WC.z();
        primary.ray.dir_x[k] = d_W.x();
        primary.ray.dir_y[k] = d_W.y();
        primary.ray.dir_z[k] = d_W.z();
        primary.ray.tnear[k] = 0.0f;
        primary.ray.tfar[k] = std::numeric_limits<float>::infinity();
        primary.ray.time[k] = 0.0f;
        primary.ray.mask[k] = ~0u;
        primary.ray.id[k] = static_cast<unsigned>(k);
        primary.ray.flags[k] = 0;
        primary.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        primary.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        // Embree may read inactive lanes of a packet: keep them well-formed.
        shadow_valid[k] = 0;
        shadow.org_x[k] = shadow.org_y[k] = shadow.org_z[k] = 0.0f;
        shadow.dir_x[k] = shadow.dir_y[k] = 0.0f;
        shadow.dir_z[k] = 1.0f;
        shadow.tnear[k] = 0.0f;
        shadow.tfar[k] = 1.0f;
        shadow.time[k] = 0.0f;
        shadow.mask[k] = ~0u;
        shadow.id[k] = static_cast<unsigned>(k);
        shadow.flags[k] = 0;
      }
      rtcIntersect16(primary_valid, top, &context, &primary);

      bool any_shadow_ray = false;
      for (int k = 0; k < kLanes; ++k) {
        if (!primary_valid[k] || primary.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
        const std::size_t pixel = lane_pixel[k];
        const unsigned body_index = primary.hit.instID[0][k];
        const Body& body = bodies[body_index];
        const unsigned tri = primary.hit.primID[k];
        const float z_m = primary.ray.tfar[k];
        frame.body_id[pixel] = static_cast<std::int32_t>(body_index);
        const Eigen::Vector3f d_W(primary.ray.dir_x[k], primary.ray.dir_y[k], primary.ray.dir_z[k]);
        Eigen::Vector3f n_W = R_WB[body_index] * body.normal_B[tri];
        float cos_incidence = n_W.dot(d_W) / d_W.norm();
        if (cos_incidence > 0.0f) {  // two-sided: make the normal face the camera
          n_W = -n_W;
        } else {
          cos_incidence = -cos_incidence;
        }
        const Eigen::Vector3f albedo = body.Albedo(tri, primary.hit.u[k], primary.hit.v[k]);
        const float shade = kAmbient + (1.0f - kAmbient) * cos_incidence;
        for (int c = 0; c < 3; ++c) frame.rgb[3 * pixel + c] = ToByte(albedo[c] * shade);

        if (noise.ideal) {
          frame.depth_m[pixel] = z_m;
          continue;
        }
        if (z_m < noise.min_range_m || z_m > noise.max_range_m) continue;
        if (cos_incidence < cos_max_incidence) continue;
        lane_z_m[k] = z_m;
        if (!noise.projector_shadow) {
          frame.depth_m[pixel] = NoisyDepth(noise, camera.fx_px, z_m, seed, pixel);
          continue;
        }
        // Towards the projector centre, from just off the surface on the camera's side.
        const Eigen::Vector3f p_W = p_WC + z_m * d_W + kShadowRayOffset_m * n_W;
        const Eigen::Vector3f to_projector_W = p_WProjector - p_W;
        shadow.org_x[k] = p_W.x();
        shadow.org_y[k] = p_W.y();
        shadow.org_z[k] = p_W.z();
        shadow.dir_x[k] = to_projector_W.x();
        shadow.dir_y[k] = to_projector_W.y();
        shadow.dir_z[k] = to_projector_W.z();
        shadow.tnear[k] = 0.0f;
        shadow.tfar[k] = 1.0f;  // the projector centre itself
        shadow.time[k] = 0.0f;
        shadow.mask[k] = ~0u;
        shadow.id[k] = static_cast<unsigned>(k);
        shadow.flags[k] = 0;
        shadow_valid[k] = -1;
        any_shadow_ray = true;
      }
      if (!any_shadow_ray) continue;
      rtcOccluded16(shadow_valid, top, &shadow_context, &shadow);
      for (int k = 0; k < kLanes; ++k) {
        // Embree sets tfar = -inf on an occluded ray.
        if (!shadow_valid[k] || shadow.tfar[k] < 0.0f) continue;
        frame.depth_m[lane_pixel[k]] =
            NoisyDepth(noise, camera.fx_px, lane_z_m[k], seed, lane_pixel[k]);
      }
    }
  }
}

}  // namespace graspd::sim

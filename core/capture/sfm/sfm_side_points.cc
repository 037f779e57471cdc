#include "core/capture/sfm/sfm_side_points.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

namespace graspd {
namespace {

void Append(SparseReconstruction* out, const Eigen::Vector3d& p_W, Rgb color,
            std::uint32_t track_length) {
  out->points_W.points.push_back(p_W.cast<float>());
  out->points_W.colors.push_back(color);
  out->track_length.push_back(track_length);
  out->reprojection_error_px.push_back(0.0f);
}

Rgb PixelColor(const ColorImage& image, double u, double v) {
  const long x = std::lround(u), y = std::lround(v);
  if (x < 0 || y < 0 || x >= static_cast<long>(image.width_px) ||
      y >= static_cast<long>(image.height_px)) {
    return Rgb{255, 255, 255};
  }
  const std::size_t i =
      (static_cast<std::size_t>(y) * image.width_px + static_cast<std::size_t>(x)) * 3;
  return Rgb{image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]};
}

bool HasUsableImage(const CaptureFrame& frame) {
  return frame.image.width_px > 0 && frame.image.height_px > 0;
}

}  // namespace

bool ProjectWithDistortion(const CaptureCameraModel& camera, const Eigen::Vector3d& p_C,
                           Eigen::Vector2d* uv_px) {
  if (!(p_C.z() > 0.0)) return false;
  const double x = p_C.x() / p_C.z(), y = p_C.y() / p_C.z();
  const std::vector<double>& d = camera.distortion;
  auto coeff = [&d](std::size_t i) { return i < d.size() ? d[i] : 0.0; };
  const double k1 = coeff(0), k2 = coeff(1), p1 = coeff(2), p2 = coeff(3), k3 = coeff(4);
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
  const PinholeIntrinsics& in = camera.intrinsics;
  *uv_px = Eigen::Vector2d(in.fx_px * xd + in.cx_px, in.fy_px * yd + in.cy_px);
  return uv_px->allFinite();
}

std::size_t AppendDepthPoints(const CaptureFrame& frame, const CaptureCameraModel& camera,
                              int stride_px, SparseReconstruction* out) {
  if (!frame.depth || frame.depth->width_px == 0 || frame.depth->height_px == 0) return 0;
  const DepthImage& depth = *frame.depth;
  const PinholeIntrinsics& in = camera.intrinsics;
  const double sx = static_cast<double>(depth.width_px) / in.width_px;
  const double sy = static_cast<double>(depth.height_px) / in.height_px;
  // Pixel centres scale about the image corner: c' = (c + 0.5) s - 0.5.
  const double fx = in.fx_px * sx, fy = in.fy_px * sy;
  const double cx = (in.cx_px + 0.5) * sx - 0.5, cy = (in.cy_px + 0.5) * sy - 0.5;
  const auto stride = static_cast<std::uint32_t>(std::max(stride_px, 1));
  const bool colored = HasUsableImage(frame);
  std::size_t added = 0;
  for (std::uint32_t v = 0; v < depth.height_px; v += stride) {
    for (std::uint32_t u = 0; u < depth.width_px; u += stride) {
      const double z = depth.at(u, v);
      if (!std::isfinite(z) || z <= 0.0) continue;
      const Eigen::Vector3d p_C((u - cx) * z / fx, (v - cy) * z / fy, z);
      const Rgb color = colored
                            ? PixelColor(frame.image, (u + 0.5) / sx - 0.5, (v + 0.5) / sy - 0.5)
                            : Rgb{255, 255, 255};
      Append(out, frame.X_WC * p_C, color, 1);
      ++added;
    }
  }
  return added;
}

std::size_t AppendFeaturePoints(const std::vector<CaptureFrame>& frames,
                                const CaptureCameraModel& camera, SparseReconstruction* out) {
  struct Merged {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::uint32_t count = 0;
    std::vector<std::size_t> frames;
  };
  std::map<std::uint64_t, Merged> by_id;  // ordered: deterministic output
  for (std::size_t f = 0; f < frames.size(); ++f) {
    for (const CaptureFeaturePoint& point : frames[f].features) {
      if (!point.p_W.allFinite()) continue;
      Merged& merged = by_id[point.id];
      merged.sum += point.p_W;
      ++merged.count;
      if (merged.frames.empty() || merged.frames.back() != f) merged.frames.push_back(f);
    }
  }
  for (const auto& [id, merged] : by_id) {
    const Eigen::Vector3d p_W = merged.sum / merged.count;
    Rgb color{255, 255, 255};
    for (std::size_t f : merged.frames) {
      if (!HasUsableImage(frames[f])) continue;
      Eigen::Vector2d uv;
      if (!ProjectWithDistortion(camera, frames[f].X_WC.inverse() * p_W, &uv)) continue;
      if (uv.x() < -0.5 || uv.y() < -0.5 || uv.x() > frames[f].image.width_px - 0.5 ||
          uv.y() > frames[f].image.height_px - 0.5) {
        continue;
      }
      color = PixelColor(frames[f].image, uv.x(), uv.y());
      break;
    }
    Append(out, p_W, color, static_cast<std::uint32_t>(merged.frames.size()));
  }
  return by_id.size();
}

}  // namespace graspd

#include "client/graspctl/render_png.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "client/graspctl/proto_geometry.h"
#include "client/graspctl/top_view.h"

namespace graspd::graspctl {
namespace {

// Projects p_F with the fitted pinhole; std::nullopt behind the camera.
std::optional<cv::Point> Project(const PinholeFit& k, const Eigen::Vector3d& p) {
  if (!(p.z() > 1e-6)) return std::nullopt;
  return cv::Point(static_cast<int>(std::lround(k.fx_px * p.x() / p.z() + k.cx_px)),
                   static_cast<int>(std::lround(k.fy_px * p.y() / p.z() + k.cy_px)));
}

cv::Mat CloudImage(const PointCloud& cloud) {
  cv::Mat image(static_cast<int>(cloud.height), static_cast<int>(cloud.width), CV_8UC3,
                cv::Scalar(0, 0, 0));
  float z_min = std::numeric_limits<float>::max(), z_max = 0;
  for (const auto& p : cloud.points) {
    if (!IsFinite(p)) continue;
    z_min = std::min(z_min, p.z());
    z_max = std::max(z_max, p.z());
  }
  const float z_span = std::max(z_max - z_min, 1e-6f);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!IsFinite(p)) continue;
    cv::Vec3b& px =
        image.at<cv::Vec3b>(static_cast<int>(i / cloud.width), static_cast<int>(i % cloud.width));
    if (cloud.has_colors()) {
      px = cv::Vec3b(cloud.colors[i].b, cloud.colors[i].g, cloud.colors[i].r);
    } else {
      // Near is bright.
      const auto g = static_cast<std::uint8_t>(40 + 200 * (1.0f - (p.z() - z_min) / z_span));
      px = cv::Vec3b(g, g, g);
    }
  }
  return image;
}

void DrawImageView(cv::Mat& image, const PinholeFit& k,
                   const graspd::v1::PlanGraspsResponse& response, const RenderOptions& options) {
  for (const auto& object : response.objects()) {
    const auto corners = BoxCorners(FromProto(object.collision_box()));
    const cv::Scalar color = ObjectColor(object.id());
    for (const auto& edge : kBoxEdges) {
      auto a = Project(k, corners[edge[0]]), b = Project(k, corners[edge[1]]);
      if (a && b) cv::line(image, *a, *b, color, 2, cv::LINE_AA);
    }
  }
  for (const auto& grasp : response.grasps()) {
    const auto rect = JawRectangle(grasp, options.jaw_length_m);
    std::optional<cv::Point> px[4];
    for (int i = 0; i < 4; ++i) px[i] = Project(k, rect[i]);
    if (!px[0] || !px[1] || !px[2] || !px[3]) continue;
    const cv::Scalar color = ObjectColor(grasp.object_id());
    // Jaws (0-1 and 2-3) thick, the opening (1-2, 3-0) thin.
    cv::line(image, *px[0], *px[1], cv::Scalar(0, 0, 255), 3, cv::LINE_AA);
    cv::line(image, *px[2], *px[3], cv::Scalar(0, 0, 255), 3, cv::LINE_AA);
    cv::line(image, *px[1], *px[2], color, 1, cv::LINE_AA);
    cv::line(image, *px[3], *px[0], color, 1, cv::LINE_AA);
    if (auto c = Project(k, FromProto(grasp.pose().position()))) {
      cv::circle(image, *c, 3, cv::Scalar(0, 255, 255), cv::FILLED);
    }
  }
}

}  // namespace

cv::Scalar ObjectColor(std::uint32_t object_id) {
  static const cv::Scalar kPalette[] = {{60, 60, 230},   {60, 200, 60},  {230, 120, 40},
                                        {40, 200, 230},  {200, 60, 200}, {230, 200, 60},
                                        {120, 120, 255}, {255, 160, 160}};
  return kPalette[object_id % std::size(kPalette)];
}

std::optional<PinholeFit> FitPinhole(const PointCloud& cloud) {
  if (!cloud.organized() || !cloud.IsConsistent()) return std::nullopt;
  // Two independent 1-D regressions; every 3rd pixel is plenty.
  double n = 0, sa = 0, su = 0, saa = 0, sau = 0, sb = 0, sv = 0, sbb = 0, sbv = 0;
  for (std::size_t i = 0; i < cloud.size(); i += 3) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!IsFinite(p) || p.z() <= 0) continue;
    const double a = p.x() / p.z(), b = p.y() / p.z();
    const double u = static_cast<double>(i % cloud.width), v = static_cast<double>(i / cloud.width);
    n += 1, sa += a, su += u, saa += a * a, sau += a * u;
    sb += b, sv += v, sbb += b * b, sbv += b * v;
  }
  if (n < 100) return std::nullopt;
  const double var_a = saa - sa * sa / n, var_b = sbb - sb * sb / n;
  if (var_a < 1e-9 || var_b < 1e-9) return std::nullopt;
  PinholeFit k;
  k.fx_px = (sau - sa * su / n) / var_a;
  k.cx_px = (su - k.fx_px * sa) / n;
  k.fy_px = (sbv - sb * sv / n) / var_b;
  k.cy_px = (sv - k.fy_px * sb) / n;
  if (!(k.fx_px > 0) || !(k.fy_px > 0)) return std::nullopt;
  double err = 0;
  for (std::size_t i = 0; i < cloud.size(); i += 3) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!IsFinite(p) || p.z() <= 0) continue;
    const double du = k.fx_px * p.x() / p.z() + k.cx_px - static_cast<double>(i % cloud.width);
    const double dv = k.fy_px * p.y() / p.z() + k.cy_px - static_cast<double>(i / cloud.width);
    err += du * du + dv * dv;
  }
  k.rms_px = std::sqrt(err / n);
  return k;
}

cv::Mat RenderPlan(const PointCloud* cloud, const graspd::v1::PlanGraspsResponse& response,
                   const RenderOptions& options) {
  if (cloud != nullptr) {
    // A cloud whose pixels do not follow a pinhole (e.g. resampled) gets a top view.
    std::optional<PinholeFit> k = FitPinhole(*cloud);
    if (k && k->rms_px < 2.0) {
      cv::Mat image = CloudImage(*cloud);
      DrawImageView(image, *k, response, options);
      return image;
    }
  }
  return RenderTopView(cloud, response, options);
}

MaybeError WritePlanPng(const std::string& path, const PointCloud* cloud,
                        const graspd::v1::PlanGraspsResponse& response,
                        const RenderOptions& options) {
  const cv::Mat image = RenderPlan(cloud, response, options);
  bool written = false;
  try {
    written = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    return InvalidArgument(path, std::string("cannot write PNG: ") + e.what());
  }
  if (!written) return InvalidArgument(path, "cannot write PNG");
  return std::nullopt;
}

}  // namespace graspd::graspctl

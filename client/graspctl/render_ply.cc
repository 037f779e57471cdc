#include "client/graspctl/render_ply.h"

#include <cmath>
#include <fstream>

#include "client/graspctl/proto_geometry.h"
#include "client/graspctl/render_png.h"
#include "core/io/cloud_file.h"

namespace graspd::graspctl {
namespace {

void AddSegment(PointCloud& out, const Eigen::Vector3d& a, const Eigen::Vector3d& b, Rgb color,
                double spacing) {
  const int n = std::max(2, static_cast<int>(std::ceil((b - a).norm() / spacing)) + 1);
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / (n - 1);
    out.points.push_back((a + t * (b - a)).cast<float>());
    out.colors.push_back(color);
  }
}

Rgb ToRgb(const cv::Scalar& bgr) {
  return Rgb{static_cast<std::uint8_t>(bgr[2]), static_cast<std::uint8_t>(bgr[1]),
             static_cast<std::uint8_t>(bgr[0])};
}

}  // namespace

PointCloud AnnotatedCloud(const PointCloud* cloud, const graspd::v1::PlanGraspsResponse& response,
                          const PlyMarkerOptions& options) {
  PointCloud out;
  out.frame_id = response.frame_id();
  std::vector<std::pair<Pose, Eigen::Vector3d>> boxes;  // X_BF, half size
  std::vector<Rgb> box_colors;
  for (const auto& object : response.objects()) {
    const OrientedBox box = FromProto(object.collision_box());
    boxes.emplace_back(box.X_FB.inverse(), 0.5 * box.size_m);
    box_colors.push_back(ToRgb(ObjectColor(object.id())));
  }
  if (cloud != nullptr) {
    for (std::size_t i = 0; i < cloud->size(); ++i) {
      const Eigen::Vector3f& p = cloud->points[i];
      if (!IsFinite(p)) continue;
      Rgb color = cloud->has_colors() ? cloud->colors[i] : Rgb{180, 180, 180};
      color = Rgb{static_cast<std::uint8_t>(color.r / 2), static_cast<std::uint8_t>(color.g / 2),
                  static_cast<std::uint8_t>(color.b / 2)};
      for (std::size_t k = 0; k < boxes.size(); ++k) {
        const Eigen::Vector3d p_B = boxes[k].first * p.cast<double>();
        if ((p_B.array().abs() <= boxes[k].second.array()).all()) {
          color = box_colors[k];
          break;
        }
      }
      out.points.push_back(p);
      out.colors.push_back(color);
    }
  }
  for (const auto& grasp : response.grasps()) {
    const Pose X_FG = FromProto(grasp.pose());
    const double hx = 0.5 * grasp.opening_m();
    for (double side : {-1.0, 1.0}) {
      // Fingertips at z = 0 in G; the fingers extend back against the approach.
      AddSegment(out, X_FG * Eigen::Vector3d(side * hx, 0, 0),
                 X_FG * Eigen::Vector3d(side * hx, 0, -options.finger_depth_m), kJawMarkerColor,
                 options.marker_spacing_m);
    }
    AddSegment(out, X_FG * Eigen::Vector3d(0, 0, -options.approach_length_m), X_FG.translation(),
               kApproachMarkerColor, options.marker_spacing_m);
  }
  out.width = static_cast<std::uint32_t>(out.points.size());
  out.height = 1;
  return out;
}

MaybeError WritePlanPly(const std::string& path, const PointCloud* cloud,
                        const graspd::v1::PlanGraspsResponse& response,
                        const PlyMarkerOptions& options) {
  const std::string bytes =
      WritePly(AnnotatedCloud(cloud, response, options), PlyEncoding::kBinaryLittleEndian);
  std::ofstream file(path, std::ios::binary);
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!file) return InvalidArgument(path, "cannot write PLY");
  return std::nullopt;
}

}  // namespace graspd::graspctl

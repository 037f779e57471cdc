#include "client/graspctl/top_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "client/graspctl/proto_geometry.h"

namespace graspd::graspctl {
namespace {

// Plane coordinates: e1, e2 span the view, n points at the viewer.
struct ViewAxes {
  Eigen::Vector3d e1, e2, n;
};

ViewAxes AxesFor(const graspd::v1::PlanGraspsResponse& response) {
  if (response.has_support_plane()) {
    const Eigen::Vector3d n = FromProto(response.support_plane().normal());
    if (n.norm() > 1e-9) {
      const Eigen::Vector3d nn = n.normalized();
      // The frame's x, projected into the plane, keeps "right" on the right.
      Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - nn.x() * nn;
      if (e1.norm() < 1e-6) e1 = Eigen::Vector3d::UnitY() - nn.y() * nn;
      e1.normalize();
      return {e1, nn.cross(e1), nn};
    }
  }
  // Camera frame without a plane: looking down -y onto x (right) and z (up in the image).
  return {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY()};
}

class TopViewCanvas {
 public:
  TopViewCanvas(const ViewAxes& axes, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                int size)
      : axes_(axes), lo_(lo), image_(size, size, CV_8UC3, cv::Scalar(30, 30, 30)) {
    const double span = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-3});
    scale_ = (size - 40) / span;
  }
  cv::Point ToPixel(const Eigen::Vector3d& p) const {
    // Image y grows downwards; e2 grows upwards.
    const double a = (p.dot(axes_.e1) - lo_.x()) * scale_ + 20;
    const double b = image_.rows - 20 - (p.dot(axes_.e2) - lo_.y()) * scale_;
    return {static_cast<int>(std::lround(a)), static_cast<int>(std::lround(b))};
  }
  cv::Mat& image() { return image_; }

 private:
  ViewAxes axes_;
  Eigen::Vector2d lo_;
  cv::Mat image_;
  double scale_ = 1.0;
};

}  // namespace

cv::Mat RenderTopView(const PointCloud* cloud, const graspd::v1::PlanGraspsResponse& response,
                      const RenderOptions& options) {
  const ViewAxes axes = AxesFor(response);
  std::vector<Eigen::Vector3d> extent_points;
  for (const auto& object : response.objects()) {
    for (const auto& c : BoxCorners(FromProto(object.collision_box()))) extent_points.push_back(c);
  }
  std::vector<std::size_t> order;
  if (cloud != nullptr) {
    for (std::size_t i = 0; i < cloud->size(); ++i) {
      if (IsFinite(cloud->points[i])) order.push_back(i);
    }
    // Draw low points first so what stands on the plane stays visible.
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return cloud->points[a].cast<double>().dot(axes.n) <
             cloud->points[b].cast<double>().dot(axes.n);
    });
    const std::size_t step = std::max<std::size_t>(1, order.size() / 20000);
    for (std::size_t j = 0; j < order.size(); j += step) {
      extent_points.push_back(cloud->points[order[j]].cast<double>());
    }
  }
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector2d hi = -lo;
  for (const auto& p : extent_points) {
    const Eigen::Vector2d q(p.dot(axes.e1), p.dot(axes.e2));
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  if (extent_points.empty()) lo = hi = Eigen::Vector2d::Zero();
  TopViewCanvas canvas(axes, lo, hi, options.top_view_px);
  cv::Mat& image = canvas.image();
  const cv::Rect bounds(0, 0, image.cols, image.rows);
  for (std::size_t i : order) {
    const cv::Point px = canvas.ToPixel(cloud->points[i].cast<double>());
    if (!bounds.contains(px)) continue;
    const Rgb c = cloud->has_colors() ? cloud->colors[i] : Rgb{170, 170, 170};
    image.at<cv::Vec3b>(px) = cv::Vec3b(c.b, c.g, c.r);
  }
  for (const auto& object : response.objects()) {
    std::vector<cv::Point> footprint, hull;
    for (const auto& c : BoxCorners(FromProto(object.collision_box()))) {
      footprint.push_back(canvas.ToPixel(c));
    }
    cv::convexHull(footprint, hull);
    cv::polylines(image, hull, true, ObjectColor(object.id()), 2, cv::LINE_AA);
  }
  for (const auto& grasp : response.grasps()) {
    const auto rect = JawRectangle(grasp, options.jaw_length_m);
    cv::Point px[4];
    for (int i = 0; i < 4; ++i) px[i] = canvas.ToPixel(rect[i]);
    cv::line(image, px[0], px[1], cv::Scalar(0, 0, 255), 3, cv::LINE_AA);
    cv::line(image, px[2], px[3], cv::Scalar(0, 0, 255), 3, cv::LINE_AA);
    cv::line(image, px[1], px[2], ObjectColor(grasp.object_id()), 1, cv::LINE_AA);
    cv::line(image, px[3], px[0], ObjectColor(grasp.object_id()), 1, cv::LINE_AA);
    cv::circle(image, canvas.ToPixel(FromProto(grasp.pose().position())), 3,
               cv::Scalar(0, 255, 255), cv::FILLED);
  }
  return image;
}

}  // namespace graspd::graspctl

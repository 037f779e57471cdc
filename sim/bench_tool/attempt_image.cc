#include "sim/bench_tool/attempt_image.h"

#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace graspd::sim {
namespace {

std::optional<cv::Point> Project(const PinholeCamera& k, const Eigen::Isometry3d& X_CW,
                                 const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_C = X_CW * p_W;
  if (p_C.z() <= 1e-3) return std::nullopt;
  return cv::Point(static_cast<int>(std::lround(k.fx_px * p_C.x() / p_C.z() + k.cx_px)),
                   static_cast<int>(std::lround(k.fy_px * p_C.y() / p_C.z() + k.cy_px)));
}

void DrawGrasp(cv::Mat& image, const PinholeCamera& k, const Eigen::Isometry3d& X_WC,
               const AttemptRecord& r, double finger_width_m, const cv::Scalar& colour) {
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  const Eigen::Isometry3d& X_WG = r.answer.X_WG;
  const auto at = [&](double x, double y, double z) {
    return Project(k, X_CW, X_WG * Eigen::Vector3d(x, y, z));
  };
  for (double side : {-1.0, 1.0}) {
    const auto a = at(side * r.answer.opening_m / 2, -finger_width_m / 2, 0);
    const auto b = at(side * r.answer.opening_m / 2, finger_width_m / 2, 0);
    if (a && b) cv::line(image, *a, *b, colour, 3, cv::LINE_AA);
  }
  const auto centre = at(0, 0, 0), pre = at(0, 0, -0.05);
  if (centre && pre) cv::line(image, *pre, *centre, colour, 1, cv::LINE_AA);
  if (centre) cv::circle(image, *centre, 3, colour, -1, cv::LINE_AA);
}

}  // namespace

bool WriteAttemptImage(const std::string& path, const RenderedFrame& frame,
                       const PinholeCamera& camera, const Eigen::Isometry3d& X_WC,
                       const AttemptRecord& record, double finger_width_m) {
  cv::Mat rgb(frame.height_px, frame.width_px, CV_8UC3,
              const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat colour;
  cv::cvtColor(rgb, colour, cv::COLOR_RGB2BGR);
  cv::Mat depth(frame.height_px, frame.width_px, CV_32F, const_cast<float*>(frame.depth_m.data()));
  double lo = 0, hi = 0;
  cv::Mat valid = depth == depth;  // NaN compares unequal
  cv::minMaxLoc(depth, &lo, &hi, nullptr, nullptr, valid);
  cv::Mat depth8;
  depth.convertTo(depth8, CV_8U, hi > lo ? -255.0 / (hi - lo) : 0.0,
                  hi > lo ? 255.0 * hi / (hi - lo) : 0.0);
  depth8.setTo(0, ~valid);
  cv::Mat depth_colour;
  cv::applyColorMap(depth8, depth_colour, cv::COLORMAP_VIRIDIS);
  depth_colour.setTo(cv::Scalar(0, 0, 0), ~valid);
  const bool success = record.execution && record.execution->outcome == GraspOutcome::kSuccess;
  const cv::Scalar grasp_colour = success ? cv::Scalar(60, 220, 60) : cv::Scalar(40, 40, 230);
  if (record.answer.has_grasp) {
    DrawGrasp(colour, camera, X_WC, record, finger_width_m, grasp_colour);
    DrawGrasp(depth_colour, camera, X_WC, record, finger_width_m, grasp_colour);
  }
  cv::Mat both;
  cv::hconcat(colour, depth_colour, both);
  std::string caption = "attempt " + std::to_string(record.attempt) + ": ";
  if (record.execution) {
    caption += GraspOutcomeName(record.execution->outcome);
    if (!record.object.empty()) caption += " (" + record.object + ")";
  } else {
    caption += record.answer.error ? "planner error" : "no grasp";
  }
  cv::putText(both, caption, cv::Point(10, 24), cv::FONT_HERSHEY_SIMPLEX, 0.7,
              cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  return cv::imwrite(path, both);
}

}  // namespace graspd::sim

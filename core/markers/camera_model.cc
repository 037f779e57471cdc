// ValidateCameraModel and ReadOpenCvCameraYaml (cv::FileStorage from memory).
#include "core/markers/camera_model.h"

#include <cmath>

#include <opencv2/core.hpp>

namespace graspd {
namespace {

bool PositiveFinite(double x) { return std::isfinite(x) && x > 0; }

Result<cv::Mat> ReadMatrix(const cv::FileStorage& fs, const std::string& key, bool required) {
  const std::string field = "camera_yaml." + key;
  const cv::FileNode node = fs[key];
  if (node.empty() || node.isNone()) {
    if (required) return InvalidArgument(field, "missing");
    return cv::Mat();
  }
  cv::Mat m;
  try {
    node >> m;
  } catch (const cv::Exception& e) {
    return InvalidArgument(field, std::string("not a matrix: ") + e.what());
  }
  if (m.empty()) return InvalidArgument(field, "not a matrix or empty");
  cv::Mat as_double;
  m.convertTo(as_double, CV_64F);
  return as_double;
}

Result<std::uint32_t> ReadSize(const cv::FileStorage& fs, const std::string& key) {
  const cv::FileNode node = fs[key];
  if (node.empty() || node.isNone()) return std::uint32_t{0};
  if (!node.isInt() && !node.isReal()) return InvalidArgument("camera_yaml." + key, "not a number");
  const double v = node.real();
  if (!std::isfinite(v) || v <= 0 || v > 1e6 || v != std::floor(v)) {
    return InvalidArgument("camera_yaml." + key, "must be a positive whole number of pixels");
  }
  return static_cast<std::uint32_t>(v);
}

}  // namespace

MaybeError ValidateCameraModel(const CameraModel& camera, const std::string& field) {
  if (camera.width_px == 0) return InvalidArgument(field + ".width_px", "must be positive");
  if (camera.height_px == 0) return InvalidArgument(field + ".height_px", "must be positive");
  if (!PositiveFinite(camera.fx_px)) return InvalidArgument(field + ".fx_px", "must be > 0");
  if (!PositiveFinite(camera.fy_px)) return InvalidArgument(field + ".fy_px", "must be > 0");
  if (!std::isfinite(camera.cx_px)) return InvalidArgument(field + ".cx_px", "not finite");
  if (!std::isfinite(camera.cy_px)) return InvalidArgument(field + ".cy_px", "not finite");
  const std::size_t n = camera.distortion.size();
  if (n != 0 && n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
    return InvalidArgument(field + ".distortion",
                           std::to_string(n) + " coefficients; OpenCV takes 4, 5, 8, 12 or 14");
  }
  for (double d : camera.distortion) {
    if (!std::isfinite(d)) return InvalidArgument(field + ".distortion", "not finite");
  }
  return std::nullopt;
}

Result<CameraModel> ReadOpenCvCameraYaml(std::string_view yaml_text) {
  if (yaml_text.empty()) return InvalidArgument("camera_yaml", "empty");
  cv::FileStorage fs;
  try {
    fs.open(std::string(yaml_text), cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const cv::Exception& e) {
    return InvalidArgument("camera_yaml", std::string("does not parse: ") + e.what());
  }
  if (!fs.isOpened()) return InvalidArgument("camera_yaml", "does not parse");
  auto k = ReadMatrix(fs, "camera_matrix", true);
  if (!k.ok()) return k.error();
  if (k->rows != 3 || k->cols != 3) {
    return InvalidArgument("camera_yaml.camera_matrix", "must be 3x3");
  }
  auto d = ReadMatrix(fs, "distortion_coefficients", false);
  if (!d.ok()) return d.error();
  if (!d->empty() && d->rows != 1 && d->cols != 1) {
    return InvalidArgument("camera_yaml.distortion_coefficients", "must be 1xN or Nx1");
  }
  auto width = ReadSize(fs, "image_width");
  if (!width.ok()) return width.error();
  auto height = ReadSize(fs, "image_height");
  if (!height.ok()) return height.error();

  CameraModel camera;
  camera.width_px = *width;
  camera.height_px = *height;
  camera.fx_px = k->at<double>(0, 0);
  camera.fy_px = k->at<double>(1, 1);
  camera.cx_px = k->at<double>(0, 2);
  camera.cy_px = k->at<double>(1, 2);
  for (int i = 0; i < static_cast<int>(d->total()); ++i) {
    camera.distortion.push_back(d->at<double>(i));
  }
  // Validate everything but the size, which the file may leave to the caller.
  CameraModel sized = camera;
  sized.width_px = sized.width_px == 0 ? 1 : sized.width_px;
  sized.height_px = sized.height_px == 0 ? 1 : sized.height_px;
  if (auto e = ValidateCameraModel(sized, "camera_yaml")) return *e;
  return camera;
}

}  // namespace graspd

#include "tests/server/demonstration/marker_scene.h"

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace graspd::testing {

std::string RenderMarkersPng(const SyntheticCamera& camera,
                             const std::vector<PlacedMarker>& markers) {
  // Rendered at kSuper times the resolution and box-filtered down, so marker
  // edges are anti-aliased the way a real sensor integrates them.
  constexpr int kSuper = 4;
  cv::Mat image(camera.height_px * kSuper, camera.width_px * kSuper, CV_8UC1, cv::Scalar(255));
  const cv::Ptr<cv::aruco::Dictionary> dictionary =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250);
  constexpr int kTexturePx = 240;
  for (const PlacedMarker& marker : markers) {
    cv::Mat texture;
    dictionary->drawMarker(marker.id, kTexturePx, texture, 1);
    const double h = marker.side_m / 2;
    const Eigen::Vector3d corners_M[4] = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
    std::vector<cv::Point2f> image_px;
    for (const Eigen::Vector3d& p_M : corners_M) {
      const Eigen::Vector3d p_C = marker.X_CM * p_M;
      const double u = camera.fx_px * p_C.x() / p_C.z() + camera.cx_px;
      const double v = camera.fy_px * p_C.y() / p_C.z() + camera.cy_px;
      // Pixel centres are integers at both resolutions.
      image_px.emplace_back(static_cast<float>((u + 0.5) * kSuper - 0.5),
                            static_cast<float>((v + 0.5) * kSuper - 0.5));
    }
    // Texture pixel centres are integers, so its outer edges lie at -0.5 and N - 0.5.
    const float lo = -0.5f, hi = kTexturePx - 0.5f;
    const std::vector<cv::Point2f> texture_px = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}};
    const cv::Mat H = cv::getPerspectiveTransform(texture_px, image_px);
    cv::Mat warped, mask;
    cv::warpPerspective(texture, warped, H, image.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT,
                        cv::Scalar(255));
    cv::Mat ones(texture.size(), CV_8UC1, cv::Scalar(255));
    cv::warpPerspective(ones, mask, H, image.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT,
                        cv::Scalar(0));
    warped.copyTo(image, mask);
  }
  cv::Mat small;
  cv::resize(image, small, cv::Size(camera.width_px, camera.height_px), 0, 0, cv::INTER_AREA);
  image = small;
  std::vector<std::uint8_t> png;
  cv::imencode(".png", image, png);
  return std::string(png.begin(), png.end());
}

}  // namespace graspd::testing

// A marker drawn by OpenCV and warped into the image at a known pose (corners
// projected with cv::projectPoints, the square mapped by a homography): the
// tracker recovers the pose within 1 cm and 2 degrees.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/markers/aruco_marker_tracker.h"

namespace graspd {
namespace {

constexpr int kId = 17;
constexpr double kSide = 0.06;
const CameraModel kCamera{640, 480, 600.0, 605.0, 322.0, 238.0, {}};

// Renders marker kId of DICT_6X6_250 at X_CM into a grey 640x480 image.
GrayImage Render(const Pose& X_CM) {
  constexpr int kMarkerPx = 240, kMarginPx = 60;
  cv::Mat marker;
  cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250)->drawMarker(kId, kMarkerPx, marker);
  cv::Mat canvas(kMarkerPx + 2 * kMarginPx, kMarkerPx + 2 * kMarginPx, CV_8UC1, cv::Scalar(255));
  marker.copyTo(canvas(cv::Rect(kMarginPx, kMarginPx, kMarkerPx, kMarkerPx)));
  // Outer edges of the black square, with pixel centres at integers.
  const float lo = kMarginPx - 0.5f, hi = kMarginPx + kMarkerPx - 0.5f;
  const std::vector<cv::Point2f> src = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}};

  const double h = kSide / 2;
  const std::vector<cv::Point3d> corners_M = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  cv::Mat r(3, 3, CV_64F), rvec, tvec(3, 1, CV_64F);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.at<double>(i, j) = X_CM.linear()(i, j);
    tvec.at<double>(i) = X_CM.translation()(i);
  }
  cv::Rodrigues(r, rvec);
  const cv::Mat k = (cv::Mat_<double>(3, 3) << kCamera.fx_px, 0, kCamera.cx_px, 0, kCamera.fy_px,
                     kCamera.cy_px, 0, 0, 1);
  std::vector<cv::Point2d> projected;
  cv::projectPoints(corners_M, rvec, tvec, k, cv::noArray(), projected);
  // Rendered kSuper times larger, then area-averaged down: an anti-aliased
  // image, as a lens and sensor would give. A small pixel u covers large
  // pixels kSuper*u .. kSuper*u + kSuper-1, centred at kSuper*u + (kSuper-1)/2.
  constexpr int kSuper = 4;
  std::vector<cv::Point2f> dst;
  for (const cv::Point2d& p : projected) {
    dst.emplace_back(static_cast<float>(kSuper * p.x + (kSuper - 1) / 2.0),
                     static_cast<float>(kSuper * p.y + (kSuper - 1) / 2.0));
  }
  const cv::Size size(kCamera.width_px, kCamera.height_px);
  cv::Mat large, image;
  cv::warpPerspective(canvas, large, cv::getPerspectiveTransform(src, dst), size * kSuper,
                      cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(110));
  cv::resize(large, image, size, 0, 0, cv::INTER_AREA);
  GrayImage out{kCamera.width_px, kCamera.height_px, {}};
  out.pixels.assign(image.data, image.data + image.total());
  return out;
}

Pose MakePose(const Eigen::Vector3d& axis, double degrees, const Eigen::Vector3d& t) {
  Pose X = Pose::Identity();
  // Start facing the camera: M's z towards it, y up (camera y is down).
  const Eigen::Matrix3d facing = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).matrix();
  X.linear() = Eigen::AngleAxisd(degrees * M_PI / 180, axis.normalized()).matrix() * facing;
  X.translation() = t;
  return X;
}

TEST(ArucoSyntheticPoseTest, RecoversKnownPosesWithin1cmAnd2Degrees) {
  auto tracker = ArucoMarkerTracker::Create(kCamera, "DICT_6X6_250", {{kId, kSide}});
  ASSERT_TRUE(tracker.ok()) << tracker.error().ToString();
  const std::vector<Pose> truths = {
      MakePose({1, 0, 0}, 0, {0.0, 0.0, 0.4}),  // face-on and upright: the SQPnP fallback
      MakePose({0.3, -0.5, 0.1}, 35, {0.05, -0.03, 0.5}),
      MakePose({1, 1, 0}, 50, {-0.08, 0.06, 0.7}),
      MakePose({0, 0, 1}, 120, {0.1, 0.05, 0.9}),
  };
  for (std::size_t i = 0; i < truths.size(); ++i) {
    SCOPED_TRACE("pose " + std::to_string(i));
    const Pose& X_CM = truths[i];
    auto found = tracker->Detect(Render(X_CM));
    ASSERT_TRUE(found.ok()) << found.error().ToString();
    ASSERT_EQ(found->size(), 1u);
    const MarkerObservation& o = found->front();
    EXPECT_EQ(o.id, kId);
    EXPECT_LT((o.X_CM.translation() - X_CM.translation()).norm(), 0.01);
    const double angle_deg =
        Eigen::AngleAxisd(o.X_CM.linear().transpose() * X_CM.linear()).angle() * 180 / M_PI;
    EXPECT_LT(angle_deg, 2.0);
    EXPECT_LT(o.reprojection_error_px, 1.0);
  }
}

}  // namespace
}  // namespace graspd

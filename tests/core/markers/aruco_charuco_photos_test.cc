// ArucoMarkerTracker on OpenCV's ChArUco calibration photos with their own
// calibration: the marker counts the data README lists, and the single-marker
// poses agree with the board's geometry (cv::aruco::CharucoBoard as oracle).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include <gtest/gtest.h>
#include <opencv2/aruco/charuco.hpp>

#include "core/markers/aruco_marker_tracker.h"
#include "tests/core/markers/marker_test_util.h"

namespace graspd {
namespace {

using testing::ArucoData;

TEST(ArucoCharucoPhotosTest, CountsAndPosesMatchTheBoard) {
  GRASPD_REQUIRE_DATA(ArucoData("tutorial_camera_charuco.yml"));
  const Result<CameraModel> camera =
      ReadOpenCvCameraYaml(testing::ReadFileBytes(ArucoData("tutorial_camera_charuco.yml")));
  ASSERT_TRUE(camera.ok()) << camera.error().ToString();
  ASSERT_EQ(camera->width_px, 640u);
  std::vector<MarkerSpec> specs;
  for (int id = 0; id < 250; ++id) specs.push_back({id, 0.02});
  auto tracker = ArucoMarkerTracker::Create(*camera, "DICT_6X6_250", specs);
  ASSERT_TRUE(tracker.ok()) << tracker.error().ToString();

  // Marker centres on the 5x7 board (squares 0.04 m, markers 0.02 m).
  const cv::Ptr<cv::aruco::CharucoBoard> board = cv::aruco::CharucoBoard::create(
      5, 7, 0.04f, 0.02f, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250));
  std::map<int, Eigen::Vector3d> centre_B;
  for (std::size_t i = 0; i < board->ids.size(); ++i) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const cv::Point3f& p : board->objPoints[i]) c += Eigen::Vector3d(p.x, p.y, p.z) / 4;
    centre_B[board->ids[i]] = c;
  }

  const std::map<std::string, std::size_t> expected_counts = {{"choriginal.jpg", 17},
                                                              {"img_00.jpg", 17},
                                                              {"img_01.jpg", 17},
                                                              {"img_02.jpg", 16},
                                                              {"img_03.jpg", 17}};
  for (const auto& [name, count] : expected_counts) {
    SCOPED_TRACE(name);
    GRASPD_REQUIRE_DATA(ArucoData(name));
    auto found = tracker->Detect(testing::ReadGray(name));
    ASSERT_TRUE(found.ok()) << found.error().ToString();
    EXPECT_EQ(found->size(), count);
    // Pairwise centre distances against the board's: single 2 cm markers at
    // 0.3-0.5 m measure depth to a few per cent, so the typical pair is
    // within 5 % and nine in ten within 15 %.
    std::vector<double> deviation;
    for (std::size_t a = 0; a < found->size(); ++a) {
      const MarkerObservation& oa = (*found)[a];
      ASSERT_TRUE(centre_B.count(oa.id)) << oa.id;
      EXPECT_LT(oa.reprojection_error_px, 1.0) << oa.id;
      for (std::size_t b = a + 1; b < found->size(); ++b) {
        const MarkerObservation& ob = (*found)[b];
        const double measured = (oa.X_CM.translation() - ob.X_CM.translation()).norm();
        const double truth = (centre_B[oa.id] - centre_B[ob.id]).norm();
        deviation.push_back(std::abs(measured / truth - 1));
      }
    }
    std::sort(deviation.begin(), deviation.end());
    const double median = deviation[deviation.size() / 2];
    const double p90 = deviation[deviation.size() * 9 / 10];
    std::printf("%s: %zu pairs, median deviation %.1f %%, 90th percentile %.1f %%\n", name.c_str(),
                deviation.size(), 100 * median, 100 * p90);
    EXPECT_LT(median, 0.05);
    EXPECT_LT(p90, 0.15);
  }
}

}  // namespace
}  // namespace graspd

// ArucoMarkerTracker on OpenCV's own tutorial photos (the reference corners
// from OpenCV's test suite), a marker blanked out, and bad arguments.
#include "core/markers/aruco_marker_tracker.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/core/markers/marker_test_util.h"

namespace graspd {
namespace {

using testing::ArucoData;

std::vector<MarkerSpec> Specs(const std::vector<int>& ids, double side_m) {
  std::vector<MarkerSpec> specs;
  for (int id : ids) specs.push_back({id, side_m});
  return specs;
}

std::vector<int> Ids(const std::vector<MarkerObservation>& obs) {
  std::vector<int> ids;
  for (const auto& o : obs) ids.push_back(o.id);
  return ids;
}

const std::vector<int> kSingleMarkerIds = {23, 40, 62, 98, 124, 203};

TEST(ArucoMarkerTrackerTest, SingleMarkersPhotoGivesSixIdsCornersAndPoses) {
  GRASPD_REQUIRE_DATA(ArucoData("singlemarkersoriginal.jpg"));
  GRASPD_REQUIRE_DATA(ArucoData("tutorial_camera_params.yml"));
  auto tracker = ArucoMarkerTracker::Create(testing::TutorialCamera(), "DICT_6X6_250",
                                            Specs(kSingleMarkerIds, 0.05));
  ASSERT_TRUE(tracker.ok()) << tracker.error().ToString();
  std::vector<int> unknown;
  auto found = tracker->Detect(testing::ReadGray("singlemarkersoriginal.jpg"), &unknown);
  ASSERT_TRUE(found.ok()) << found.error().ToString();
  EXPECT_EQ(Ids(*found), kSingleMarkerIds);
  EXPECT_TRUE(unknown.empty());

  const auto id40 = std::find_if(found->begin(), found->end(), [](auto& o) { return o.id == 40; });
  ASSERT_NE(id40, found->end());
  const Eigen::Vector2d reference[4] = {{359, 310}, {404, 310}, {410, 350}, {362, 350}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT((id40->corners_px[i] - reference[i]).norm(), 1.0) << "corner " << i;
  }
  for (const MarkerObservation& o : *found) {
    const double distance = o.X_CM.translation().norm();
    EXPECT_GT(distance, 0.2) << o.id;
    EXPECT_LT(distance, 2.0) << o.id;
    EXPECT_GT(o.X_CM.translation().z(), 0) << o.id;  // in front of the camera
    EXPECT_LT(o.reprojection_error_px, 1.0) << o.id;
    // z of M points back towards the camera (the marker faces it).
    EXPECT_LT(o.X_CM.linear().col(2).dot(o.X_CM.translation()), 0) << o.id;
    EXPECT_TRUE(o.X_CM.linear().isUnitary(1e-9));
  }
}

TEST(ArucoMarkerTrackerTest, UnconfiguredIdsAreSkippedAndCounted) {
  GRASPD_REQUIRE_DATA(ArucoData("singlemarkersoriginal.jpg"));
  auto tracker = ArucoMarkerTracker::Create(testing::TutorialCamera(), "DICT_6X6_250",
                                            Specs({40, 7}, 0.05));  // 7 is not in the photo
  ASSERT_TRUE(tracker.ok()) << tracker.error().ToString();
  std::vector<int> unknown;
  auto found = tracker->Detect(testing::ReadGray("singlemarkersoriginal.jpg"), &unknown);
  ASSERT_TRUE(found.ok()) << found.error().ToString();
  EXPECT_EQ(Ids(*found), std::vector<int>{40});
  std::sort(unknown.begin(), unknown.end());
  EXPECT_EQ(unknown, (std::vector<int>{23, 62, 98, 124, 203}));
}

TEST(ArucoMarkerTrackerTest, BlankedMarkerIsMissingAndTheOthersRemain) {
  GRASPD_REQUIRE_DATA(ArucoData("singlemarkersoriginal.jpg"));
  auto tracker = ArucoMarkerTracker::Create(testing::TutorialCamera(), "DICT_6X6_250",
                                            Specs(kSingleMarkerIds, 0.05));
  ASSERT_TRUE(tracker.ok()) << tracker.error().ToString();
  GrayImage image = testing::ReadGray("singlemarkersoriginal.jpg");
  auto all = tracker->Detect(image);
  ASSERT_TRUE(all.ok());
  const auto id40 = std::find_if(all->begin(), all->end(), [](auto& o) { return o.id == 40; });
  ASSERT_NE(id40, all->end());
  // Paint id 40 white, well beyond its corners, in place.
  cv::Mat view(static_cast<int>(image.height_px), static_cast<int>(image.width_px), CV_8UC1,
               image.pixels.data());
  std::vector<cv::Point> quad;
  const Eigen::Vector2d centre =
      (id40->corners_px[0] + id40->corners_px[1] + id40->corners_px[2] + id40->corners_px[3]) / 4;
  for (const Eigen::Vector2d& c : id40->corners_px) {
    const Eigen::Vector2d grown = centre + 1.3 * (c - centre);
    quad.emplace_back(static_cast<int>(grown.x()), static_cast<int>(grown.y()));
  }
  cv::fillConvexPoly(view, quad, cv::Scalar(255));
  auto rest = tracker->Detect(image);
  ASSERT_TRUE(rest.ok()) << rest.error().ToString();
  EXPECT_EQ(Ids(*rest), (std::vector<int>{23, 62, 98, 124, 203}));
  // The others do not move.
  for (const MarkerObservation& o : *rest) {
    const auto before =
        std::find_if(all->begin(), all->end(), [&](auto& a) { return a.id == o.id; });
    EXPECT_LT((o.X_CM.translation() - before->X_CM.translation()).norm(), 1e-6);
  }
}

TEST(ArucoMarkerTrackerTest, GridBoardWithCustomDictionaryFindsAll35) {
  GRASPD_REQUIRE_DATA(ArucoData("gboriginal.png"));
  GRASPD_REQUIRE_DATA(ArucoData("tutorial_dict.yml"));
  std::vector<int> ids(35);
  for (int i = 0; i < 35; ++i) ids[i] = i;
  auto tracker = ArucoMarkerTracker::Create(testing::TutorialCamera(),
                                            testing::ReadFileBytes(ArucoData("tutorial_dict.yml")),
                                            Specs(ids, 0.04));
  ASSERT_TRUE(tracker.ok()) << tracker.error().ToString();
  auto found = tracker->Detect(testing::ReadGray("gboriginal.png"));
  ASSERT_TRUE(found.ok()) << found.error().ToString();
  EXPECT_EQ(Ids(*found), ids);
  // This camera model is the tutorials' nominal one, not this photo's own
  // calibration: a corner or two sits off the ideal square by about a pixel.
  std::vector<double> errors;
  for (const MarkerObservation& o : *found) {
    errors.push_back(o.reprojection_error_px);
    EXPECT_LT(o.reprojection_error_px, 2.0) << o.id;
    EXPECT_GT(o.X_CM.translation().norm(), 0.2) << o.id;
    EXPECT_LT(o.X_CM.translation().norm(), 2.0) << o.id;
  }
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.5);
}

TEST(ArucoMarkerTrackerTest, ConcurrentDetectsAgree) {
  GRASPD_REQUIRE_DATA(ArucoData("singlemarkersoriginal.jpg"));
  auto tracker = ArucoMarkerTracker::Create(testing::TutorialCamera(), "DICT_6X6_250",
                                            Specs(kSingleMarkerIds, 0.05));
  ASSERT_TRUE(tracker.ok());
  const GrayImage image = testing::ReadGray("singlemarkersoriginal.jpg");
  const auto reference = tracker->Detect(image);
  ASSERT_TRUE(reference.ok());
  std::vector<std::vector<MarkerObservation>> results(2);
  std::vector<std::thread> threads;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto& r : results) {
    threads.emplace_back([&tracker, &image, &r] {
      for (int i = 0; i < 5; ++i) r = *tracker->Detect(image);
    });
  }
  for (auto& t : threads) t.join();
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("10 detections at 640x480 on 2 threads: %.1f ms\n", ms);
  for (const auto& r : results) {
    ASSERT_EQ(Ids(r), kSingleMarkerIds);
    for (std::size_t i = 0; i < r.size(); ++i) {
      EXPECT_TRUE(r[i].X_CM.isApprox((*reference)[i].X_CM, 1e-12));
    }
  }
}

TEST(ArucoMarkerTrackerTest, BadArgumentsNameTheField) {
  const CameraModel camera{640, 480, 600, 600, 320, 240, {}};
  const auto create_field = [&](const CameraModel& c, const std::string& dict,
                                std::vector<MarkerSpec> specs) {
    auto r = ArucoMarkerTracker::Create(c, dict, std::move(specs));
    EXPECT_FALSE(r.ok());
    if (r.ok()) return std::string("ok");
    EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
    return r.error().field;
  };
  EXPECT_EQ(create_field(camera, "DICT_9X9_1", Specs({1}, 0.05)), "dictionary");
  EXPECT_EQ(
      create_field(camera, "nmarkers: 2\nmarkersize: 2\nmarker_0: \"0101\"\n", Specs({1}, 0.05)),
      "dictionary");
  EXPECT_EQ(create_field(camera, "nmarkers: 1\nmarkersize: 2\nmarker_0: \"0101010101\"\n",
                         Specs({0}, 0.05)),
            "dictionary");
  EXPECT_EQ(create_field(camera, "DICT_4X4_50", Specs({50}, 0.05)), "markers[0].id");
  EXPECT_EQ(create_field(camera, "DICT_4X4_50", Specs({3, -1}, 0.05)), "markers[1].id");
  EXPECT_EQ(create_field(camera, "DICT_4X4_50", Specs({3, 3}, 0.05)), "markers[1].id");
  EXPECT_EQ(create_field(camera, "DICT_4X4_50", Specs({3}, 0.0)), "markers[0].side_m");
  EXPECT_EQ(create_field(camera, "DICT_4X4_50", {}), "markers");
  CameraModel bad = camera;
  bad.fx_px = 0;
  EXPECT_EQ(create_field(bad, "DICT_4X4_50", Specs({3}, 0.05)), "camera.fx_px");

  auto tracker = ArucoMarkerTracker::Create(camera, "DICT_4X4_50", Specs({3}, 0.05));
  ASSERT_TRUE(tracker.ok());
  const auto detect_field = [&](const GrayImage& image) {
    auto r = tracker->Detect(image);
    EXPECT_FALSE(r.ok());
    return r.ok() ? std::string("ok") : r.error().field;
  };
  EXPECT_EQ(detect_field(GrayImage{}), "image");
  EXPECT_EQ(detect_field(GrayImage{640, 480, std::vector<std::uint8_t>(10)}), "image");
  EXPECT_EQ(detect_field(GrayImage{320, 480, std::vector<std::uint8_t>(320 * 480)}),
            "image.width_px");
  EXPECT_EQ(detect_field(GrayImage{640, 240, std::vector<std::uint8_t>(640 * 240)}),
            "image.height_px");
  // A blank frame is valid and holds no markers.
  auto none = tracker->Detect(GrayImage{640, 480, std::vector<std::uint8_t>(640 * 480, 200)});
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->empty());
}

}  // namespace
}  // namespace graspd

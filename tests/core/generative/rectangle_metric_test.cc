// The rectangle metric on hand-made rectangles; OpenCV's convex intersection as the oracle.
#include "core/generative/rectangle_metric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace graspd {
namespace {

ImageGrasp G(double u, double v, double angle, double width, double jaw) {
  return ImageGrasp{u, v, angle, width, jaw};
}

double OracleIou(const GraspRectangle& a, const GraspRectangle& b) {
  std::vector<cv::Point2f> pa, pb, inter;
  for (const auto& c : a.corners_px) pa.emplace_back(c.x(), c.y());
  for (const auto& c : b.corners_px) pb.emplace_back(c.x(), c.y());
  const double i = cv::intersectConvexConvex(pa, pb, inter);
  return i / (cv::contourArea(pa) + cv::contourArea(pb) - i);
}

TEST(RectangleMetricTest, IdenticalRectanglesHaveIouOne) {
  const GraspRectangle r = RectangleFromImageGrasp(G(100, 50, 0.3, 40, 20));
  EXPECT_NEAR(RectangleIou(r, r), 1.0, 1e-12);
  EXPECT_TRUE(RectangleMatches(r, r));
}

TEST(RectangleMetricTest, HalfOverlapOfAxisAlignedBoxes) {
  // 40x20 boxes shifted by 20 px along x: intersection 20x20 = 400, union 1200.
  const GraspRectangle a = RectangleFromImageGrasp(G(0, 0, 0, 40, 20));
  const GraspRectangle b = RectangleFromImageGrasp(G(20, 0, 0, 40, 20));
  EXPECT_NEAR(RectangleIou(a, b), 1.0 / 3.0, 1e-12);
  const GraspRectangle far = RectangleFromImageGrasp(G(100, 0, 0, 40, 20));
  EXPECT_EQ(RectangleIou(a, far), 0.0);
}

TEST(RectangleMetricTest, RotatedIouMatchesOpenCv) {
  for (int k = 0; k < 12; ++k) {
    const GraspRectangle a = RectangleFromImageGrasp(G(50, 60, 0.1 * k, 50, 25));
    const GraspRectangle b = RectangleFromImageGrasp(G(55 + k, 58, 0.7 - 0.05 * k, 45, 30));
    EXPECT_NEAR(RectangleIou(a, b), OracleIou(a, b), 1e-4) << k;
    EXPECT_NEAR(RectangleIou(a, b), RectangleIou(b, a), 1e-9);
  }
}

TEST(RectangleMetricTest, AngleWrapsAtPi) {
  EXPECT_NEAR(AngleDifferenceModPi(0.0, std::numbers::pi), 0.0, 1e-12);
  EXPECT_NEAR(AngleDifferenceModPi(0.1, std::numbers::pi - 0.1), 0.2, 1e-12);
  EXPECT_NEAR(AngleDifferenceModPi(-1.5, 1.5), std::numbers::pi - 3.0, 1e-12);
  // A rectangle drawn from its other end is the same grasp.
  GraspRectangle r = RectangleFromImageGrasp(G(0, 0, 0.2, 40, 20));
  GraspRectangle flipped{{r.corners_px[2], r.corners_px[3], r.corners_px[0], r.corners_px[1]}};
  EXPECT_NEAR(AngleDifferenceModPi(RectangleAngle(r), RectangleAngle(flipped)), 0.0, 1e-9);
  EXPECT_TRUE(RectangleMatches(r, flipped));
}

TEST(RectangleMetricTest, AngleThresholdIsThirtyDegrees) {
  const GraspRectangle truth = RectangleFromImageGrasp(G(0, 0, 0, 60, 30));
  const double deg = std::numbers::pi / 180;
  EXPECT_TRUE(RectangleMatches(RectangleFromImageGrasp(G(0, 0, 29 * deg, 60, 30)), truth));
  EXPECT_FALSE(RectangleMatches(RectangleFromImageGrasp(G(0, 0, 31 * deg, 60, 30)), truth));
  EXPECT_TRUE(RectangleMatches(RectangleFromImageGrasp(G(0, 0, 179 * deg, 60, 30)), truth));
}

TEST(RectangleMetricTest, IouThresholdIsStrict) {
  // Same angle, shifted so that IoU is exactly 1/3 and then below 1/4.
  const GraspRectangle truth = RectangleFromImageGrasp(G(0, 0, 0, 40, 20));
  EXPECT_TRUE(RectangleMatches(RectangleFromImageGrasp(G(20, 0, 0, 40, 20)), truth));
  // Shift 25: intersection 15x20 = 300, union 1300 → 0.23.
  EXPECT_FALSE(RectangleMatches(RectangleFromImageGrasp(G(25, 0, 0, 40, 20)), truth));
  std::vector<GraspRectangle> many{RectangleFromImageGrasp(G(200, 0, 0, 40, 20)), truth};
  EXPECT_TRUE(MatchesAnyRectangle(RectangleFromImageGrasp(G(20, 0, 0, 40, 20)), many));
}

TEST(RectangleMetricTest, DegenerateRectanglesNeverMatch) {
  const GraspRectangle truth = RectangleFromImageGrasp(G(0, 0, 0, 40, 20));
  EXPECT_EQ(RectangleIou(RectangleFromImageGrasp(G(0, 0, 0, 0, 20)), truth), 0.0);
}

}  // namespace
}  // namespace graspd

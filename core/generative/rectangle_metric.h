#pragma once
// The Cornell rectangle metric: a predicted grasp rectangle is correct when
// its angle is within 30° of a ground-truth rectangle's (angles wrap at π)
// and the two rectangles' intersection over union exceeds 0.25. Pixels: x =
// column, y = row. Thread-safe.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "core/grasp/grasp.h"

namespace graspd {

// Four corners in order; the edge corner 0 → corner 1 runs along the closing
// direction (its length is the opening), corner 1 → 2 along the jaw.
struct GraspRectangle {
  std::array<Eigen::Vector2d, 4> corners_px;
  Eigen::Vector2d Center() const;
};

GraspRectangle RectangleFromImageGrasp(const ImageGrasp& grasp);

// Angle of edge 0 → 1, image x towards image y, in [-π/2, π/2).
double RectangleAngle(const GraspRectangle& rect);

// |a − b| modulo π, in [0, π/2].
double AngleDifferenceModPi(double a_rad, double b_rad);

// Area of a simple polygon (absolute shoelace).
double PolygonArea(const std::vector<Eigen::Vector2d>& polygon);

// The part of `subject` (any simple polygon) inside `convex_clip` (convex,
// either orientation): Sutherland–Hodgman. Empty when they do not overlap.
std::vector<Eigen::Vector2d> ClipPolygon(const std::vector<Eigen::Vector2d>& subject,
                                         const std::vector<Eigen::Vector2d>& convex_clip);

// IoU of the two quadrilaterals; `a` must be convex (a predicted rectangle).
// 0 when either is degenerate.
double RectangleIou(const GraspRectangle& a, const GraspRectangle& b);

struct RectangleMetricOptions {
  double max_angle_difference_rad = 0.5235987755982988;  // 30°
  double min_iou = 0.25;                                 // strictly above
};

bool RectangleMatches(const GraspRectangle& predicted, const GraspRectangle& truth,
                      const RectangleMetricOptions& options = {});
bool MatchesAnyRectangle(const GraspRectangle& predicted, const std::vector<GraspRectangle>& truth,
                         const RectangleMetricOptions& options = {});

}  // namespace graspd

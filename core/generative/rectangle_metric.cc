#include "core/generative/rectangle_metric.h"

#include <cmath>
#include <numbers>

namespace graspd {
namespace {

using Polygon = std::vector<Eigen::Vector2d>;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double SignedArea(const Polygon& p) {
  double twice = 0;
  for (std::size_t i = 0; i < p.size(); ++i) twice += Cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * twice;
}

Polygon ToPolygon(const GraspRectangle& r) {
  return Polygon(r.corners_px.begin(), r.corners_px.end());
}

}  // namespace

Eigen::Vector2d GraspRectangle::Center() const {
  return 0.25 * (corners_px[0] + corners_px[1] + corners_px[2] + corners_px[3]);
}

GraspRectangle RectangleFromImageGrasp(const ImageGrasp& g) {
  const Eigen::Vector2d c(g.center_u_px, g.center_v_px);
  const Eigen::Vector2d along =
      0.5 * g.width_px * Eigen::Vector2d(std::cos(g.angle_rad), std::sin(g.angle_rad));
  const Eigen::Vector2d across =
      0.5 * g.jaw_length_px * Eigen::Vector2d(-std::sin(g.angle_rad), std::cos(g.angle_rad));
  return GraspRectangle{
      {c - along - across, c + along - across, c + along + across, c - along + across}};
}

double RectangleAngle(const GraspRectangle& r) {
  const Eigen::Vector2d e = r.corners_px[1] - r.corners_px[0];
  double a = std::atan2(e.y(), e.x());
  // Wrap to [-π/2, π/2): a grasp's closing direction has no sign.
  a = std::fmod(a + std::numbers::pi / 2, std::numbers::pi);
  if (a < 0) a += std::numbers::pi;
  return a - std::numbers::pi / 2;
}

double AngleDifferenceModPi(double a, double b) {
  double d = std::fmod(std::abs(a - b), std::numbers::pi);
  return std::min(d, std::numbers::pi - d);
}

double PolygonArea(const Polygon& polygon) { return std::abs(SignedArea(polygon)); }

Polygon ClipPolygon(const Polygon& subject, const Polygon& convex_clip) {
  if (subject.size() < 3 || convex_clip.size() < 3) return {};
  const double orientation = SignedArea(convex_clip) >= 0 ? 1.0 : -1.0;
  Polygon output = subject;
  for (std::size_t i = 0; i < convex_clip.size() && !output.empty(); ++i) {
    const Eigen::Vector2d& a = convex_clip[i];
    const Eigen::Vector2d& b = convex_clip[(i + 1) % convex_clip.size()];
    // Inside = on the left of a→b for a counter-clockwise clip polygon.
    auto side = [&](const Eigen::Vector2d& p) { return orientation * Cross(b - a, p - a); };
    const Polygon input = std::move(output);
    output.clear();
    for (std::size_t j = 0; j < input.size(); ++j) {
      const Eigen::Vector2d& p = input[j];
      const Eigen::Vector2d& q = input[(j + 1) % input.size()];
      const double sp = side(p), sq = side(q);
      if (sp >= 0) output.push_back(p);
      if ((sp >= 0) != (sq >= 0)) output.push_back(p + (q - p) * (sp / (sp - sq)));
    }
  }
  return output.size() >= 3 ? output : Polygon{};
}

double RectangleIou(const GraspRectangle& a, const GraspRectangle& b) {
  const Polygon pa = ToPolygon(a), pb = ToPolygon(b);
  const double area_a = PolygonArea(pa), area_b = PolygonArea(pb);
  if (!(area_a > 1e-12) || !(area_b > 1e-12)) return 0.0;
  const double inter = PolygonArea(ClipPolygon(pb, pa));
  const double uni = area_a + area_b - inter;
  return uni > 0 ? inter / uni : 0.0;
}

bool RectangleMatches(const GraspRectangle& predicted, const GraspRectangle& truth,
                      const RectangleMetricOptions& options) {
  if (AngleDifferenceModPi(RectangleAngle(predicted), RectangleAngle(truth)) >
      options.max_angle_difference_rad) {
    return false;
  }
  return RectangleIou(predicted, truth) > options.min_iou;
}

bool MatchesAnyRectangle(const GraspRectangle& predicted, const std::vector<GraspRectangle>& truth,
                         const RectangleMetricOptions& options) {
  for (const GraspRectangle& t : truth) {
    if (RectangleMatches(predicted, t, options)) return true;
  }
  return false;
}

}  // namespace graspd

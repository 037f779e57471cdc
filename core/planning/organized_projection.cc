#include "core/planning/organized_projection.h"

#include <cmath>

#include <Eigen/Dense>

namespace graspd {
namespace {

// Fits pixel = f * ratio + c on samples; returns (f, c) and the RMS residual.
struct LineFit {
  double f = 0, c = 0, rms = 0;
};
LineFit FitLine(const std::vector<Eigen::Vector2d>& samples) {
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  for (const auto& s : samples) {
    const Eigen::Vector2d row(s.x(), 1.0);
    A.noalias() += row * row.transpose();
    b += row * s.y();
  }
  LineFit fit;
  const Eigen::Vector2d sol = A.ldlt().solve(b);
  fit.f = sol.x();
  fit.c = sol.y();
  double sq = 0;
  for (const auto& s : samples) sq += std::pow(fit.f * s.x() + fit.c - s.y(), 2);
  fit.rms = std::sqrt(sq / static_cast<double>(samples.size()));
  return fit;
}

}  // namespace

std::optional<PinholeProjection> EstimateProjection(const PointCloud& cloud) {
  if (!cloud.organized() || cloud.width < 2) return std::nullopt;
  std::vector<Eigen::Vector2d> su, sv;  // (x/z, u) and (y/z, v)
  const std::uint32_t step = 7;         // a sparse regular sample is plenty for 4 numbers
  for (std::uint32_t v = 0; v < cloud.height; v += step) {
    for (std::uint32_t u = 0; u < cloud.width; u += step) {
      const Eigen::Vector3f& p = cloud.points[v * cloud.width + u];
      if (!IsFinite(p) || !(p.z() > 1e-6f)) continue;
      su.emplace_back(p.x() / p.z(), u);
      sv.emplace_back(p.y() / p.z(), v);
    }
  }
  if (su.size() < 50) return std::nullopt;
  const LineFit fu = FitLine(su), fv = FitLine(sv);
  // A real organized depth image reprojects to its pixel grid within a pixel or two.
  if (!(fu.f > 0 && fv.f > 0 && fu.rms < 3.0 && fv.rms < 3.0)) return std::nullopt;
  return PinholeProjection{fu.f, fv.f, fu.c, fv.c};
}

ImageGrasp ProjectGrasp(const Grasp& g, const Gripper& gripper, const PinholeProjection& cam) {
  const Eigen::Vector3d o = g.X_FG.translation();
  const Eigen::Vector3d x = g.X_FG.linear().col(0), y = g.X_FG.linear().col(1);
  ImageGrasp ig;
  const auto c = cam.Project(o);
  const auto a = cam.Project(o - 0.5 * g.opening_m * x);
  const auto b = cam.Project(o + 0.5 * g.opening_m * x);
  const auto ja = cam.Project(o - 0.5 * gripper.finger_width_m * y);
  const auto jb = cam.Project(o + 0.5 * gripper.finger_width_m * y);
  if (!c || !a || !b || !ja || !jb) return ig;
  ig.center_u_px = c->x();
  ig.center_v_px = c->y();
  ig.angle_rad = std::atan2(b->y() - a->y(), b->x() - a->x());
  ig.width_px = (*b - *a).norm();
  ig.jaw_length_px = (*jb - *ja).norm();
  return ig;
}

}  // namespace graspd

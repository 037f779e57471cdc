#include "core/capture/sfm/triangulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "core/common/check.h"

namespace graspd {
namespace {

// Linear triangulation: each observation gives two rows of A p = 0 (p
// homogeneous) from the normalized coordinates x = K^-1 [u v 1] and [R|t].
bool LinearTriangulate(std::span<const PinholeView> views,
                       std::span<const PixelObservation> observations, Eigen::Vector3d* p_W) {
  Eigen::Matrix4d normal_matrix = Eigen::Matrix4d::Zero();
  for (const PixelObservation& obs : observations) {
    const PinholeView& view = views[obs.view];
    const Eigen::Vector3d x = view.K.inverse() * obs.uv_px.homogeneous();
    const Eigen::Matrix<double, 3, 4> Rt = view.X_CW.matrix().topRows<3>();
    Eigen::Matrix<double, 2, 4> rows;
    rows.row(0) = x.x() * Rt.row(2) - Rt.row(0);
    rows.row(1) = x.y() * Rt.row(2) - Rt.row(1);
    normal_matrix += rows.transpose() * rows;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(normal_matrix);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::Vector4d h = solver.eigenvectors().col(0);
  if (!h.allFinite() || std::abs(h.w()) < 1e-12) return false;
  *p_W = h.head<3>() / h.w();
  return p_W->allFinite();
}

// Gauss-Newton on the sum of squared pixel residuals.
void Refine(std::span<const PinholeView> views, std::span<const PixelObservation> observations,
            int iterations, Eigen::Vector3d* p_W) {
  for (int it = 0; it < iterations; ++it) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    for (const PixelObservation& obs : observations) {
      const PinholeView& view = views[obs.view];
      const Eigen::Vector3d p_C = view.X_CW * *p_W;
      if (p_C.z() <= 1e-12) return;  // cheirality decides later
      const double inv_z = 1.0 / p_C.z();
      const Eigen::Vector2d xy = p_C.head<2>() * inv_z;
      const Eigen::Matrix2d Kxy = view.K.topLeftCorner<2, 2>();
      const Eigen::Vector2d uv = Kxy * xy + view.K.topRightCorner<2, 1>();
      Eigen::Matrix<double, 2, 3> d_xy_d_pC;
      d_xy_d_pC << inv_z, 0, -xy.x() * inv_z, 0, inv_z, -xy.y() * inv_z;
      const Eigen::Matrix<double, 2, 3> J = Kxy * d_xy_d_pC * view.X_CW.linear();
      const Eigen::Vector2d r = uv - obs.uv_px;
      JtJ += J.transpose() * J;
      Jtr += J.transpose() * r;
    }
    const Eigen::Vector3d step = JtJ.ldlt().solve(-Jtr);
    if (!step.allFinite()) return;
    *p_W += step;
    if (step.norm() < 1e-12 * (1.0 + p_W->norm())) return;
  }
}

double MaxRayAngleDeg(std::span<const PinholeView> views,
                      std::span<const PixelObservation> observations, const Eigen::Vector3d& p_W) {
  std::vector<Eigen::Vector3d> rays;
  rays.reserve(observations.size());
  for (const PixelObservation& obs : observations) {
    rays.push_back((views[obs.view].CenterInWorld() - p_W).normalized());
  }
  double min_cos = 1.0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    for (std::size_t j = i + 1; j < rays.size(); ++j)
      min_cos = std::min(min_cos, rays[i].dot(rays[j]));
  }
  return std::acos(std::clamp(min_cos, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

}  // namespace

Eigen::Vector2d PinholeView::Project(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p_C = X_CW * p_W;
  return (K * p_C).hnormalized();
}

const char* TriangulationStatusName(TriangulationStatus status) {
  switch (status) {
    case TriangulationStatus::kOk:
      return "ok";
    case TriangulationStatus::kDegenerate:
      return "degenerate";
    case TriangulationStatus::kBehindCamera:
      return "behind camera";
    case TriangulationStatus::kReprojection:
      return "reprojection";
    case TriangulationStatus::kSmallAngle:
      return "small angle";
  }
  return "unknown";
}

TriangulatedPoint TriangulatePoint(std::span<const PinholeView> views,
                                   std::span<const PixelObservation> observations,
                                   const TriangulationOptions& options) {
  TriangulatedPoint out;
  for (const PixelObservation& obs : observations) GRASPD_CHECK(obs.view < views.size());
  if (observations.size() < 2) return out;
  if (!LinearTriangulate(views, observations, &out.p_W)) return out;
  // Refining a point behind a camera would pull it through the singularity.
  for (const PixelObservation& obs : observations) {
    if (!(views[obs.view].Depth(out.p_W) > 0.0)) {
      out.status = TriangulationStatus::kBehindCamera;
      return out;
    }
  }
  Refine(views, observations, options.refine_iterations, &out.p_W);
  if (!out.p_W.allFinite()) return out;
  double sum = 0.0;
  for (const PixelObservation& obs : observations) {
    const PinholeView& view = views[obs.view];
    if (!(view.Depth(out.p_W) > 0.0)) {
      out.status = TriangulationStatus::kBehindCamera;
      return out;
    }
    const double error = (view.Project(out.p_W) - obs.uv_px).norm();
    sum += error;
    out.max_reprojection_px = std::max(out.max_reprojection_px, error);
  }
  out.mean_reprojection_px = sum / static_cast<double>(observations.size());
  out.max_angle_deg = MaxRayAngleDeg(views, observations, out.p_W);
  if (!(out.max_reprojection_px <= options.max_reprojection_px)) {
    out.status = TriangulationStatus::kReprojection;
  } else if (!(out.max_angle_deg >= options.min_angle_deg)) {
    out.status = TriangulationStatus::kSmallAngle;
  } else {
    out.status = TriangulationStatus::kOk;
  }
  return out;
}

TriangulatedPoint TriangulateRobust(std::span<const PinholeView> views,
                                    std::span<const PixelObservation> observations,
                                    const TriangulationOptions& options,
                                    std::size_t min_observations, std::vector<bool>* kept) {
  GRASPD_CHECK(kept != nullptr);
  min_observations = std::max<std::size_t>(min_observations, 2);
  std::vector<std::size_t> active(observations.size());
  for (std::size_t i = 0; i < active.size(); ++i) active[i] = i;
  std::vector<PixelObservation> subset(observations.begin(), observations.end());
  TriangulatedPoint point;
  while (true) {
    point = TriangulatePoint(views, subset, options);
    const bool retry = point.status == TriangulationStatus::kReprojection ||
                       point.status == TriangulationStatus::kBehindCamera;
    if (!retry || subset.size() <= min_observations) break;
    // The worst observation: largest reprojection error, or behind its camera.
    std::size_t worst = 0;
    double worst_error = -1.0;
    for (std::size_t i = 0; i < subset.size(); ++i) {
      const PinholeView& view = views[subset[i].view];
      const double error = view.Depth(point.p_W) > 0.0
                               ? (view.Project(point.p_W) - subset[i].uv_px).norm()
                               : std::numeric_limits<double>::infinity();
      if (error > worst_error) {
        worst_error = error;
        worst = i;
      }
    }
    subset.erase(subset.begin() + static_cast<std::ptrdiff_t>(worst));
    active.erase(active.begin() + static_cast<std::ptrdiff_t>(worst));
  }
  kept->assign(observations.size(), false);
  if (point.status == TriangulationStatus::kOk) {
    for (std::size_t i : active) (*kept)[i] = true;
  }
  return point;
}

}  // namespace graspd

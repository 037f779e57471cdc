#include "core/capture/sfm/sfm_frame_pairs.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

namespace graspd {

std::optional<Eigen::Vector3d> ConvergencePoint(const std::vector<Pose>& X_WC) {
  if (X_WC.size() < 2) return std::nullopt;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Pose& X : X_WC) {
    const Eigen::Vector3d d = X.linear().col(2);
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - d * d.transpose();
    A += P;
    b += P * X.translation();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(A);
  const Eigen::Vector3d eig = solver.eigenvalues();
  // Near-parallel axes leave a direction unconstrained.
  if (!(eig.minCoeff() > 1e-3 * eig.maxCoeff())) return std::nullopt;
  const Eigen::Vector3d p = A.ldlt().solve(b);
  if (!p.allFinite()) return std::nullopt;
  std::size_t in_front = 0;
  for (const Pose& X : X_WC) {
    if (X.linear().col(2).dot(p - X.translation()) > 0.0) ++in_front;
  }
  if (2 * in_front <= X_WC.size()) return std::nullopt;
  return p;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> SelectFramePairs(
    const std::vector<Pose>& X_WC, const FramePairOptions& options) {
  const std::size_t n = X_WC.size();
  double scale_m = 1.0;
  if (std::optional<Eigen::Vector3d> focus = ConvergencePoint(X_WC)) {
    std::vector<double> distances;
    for (const Pose& X : X_WC) distances.push_back((X.translation() - *focus).norm());
    std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(n / 2),
                     distances.end());
    if (distances[n / 2] > 0.0) scale_m = distances[n / 2];
  }
  const double min_cos = std::cos(options.max_view_angle_deg * std::numbers::pi / 180.0);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::pair<double, std::uint32_t>> candidates;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double cos_angle = X_WC[i].linear().col(2).dot(X_WC[j].linear().col(2));
      if (cos_angle < min_cos) continue;
      const double distance =
          (X_WC[i].translation() - X_WC[j].translation()).norm() / scale_m + (1.0 - cos_angle);
      candidates.emplace_back(distance, static_cast<std::uint32_t>(j));
    }
    const std::size_t keep =
        std::min(candidates.size(), static_cast<std::size_t>(std::max(options.neighbours, 0)));
    std::partial_sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(keep),
                      candidates.end());
    for (std::size_t k = 0; k < keep; ++k) {
      const auto a = static_cast<std::uint32_t>(i);
      const std::uint32_t b = candidates[k].second;
      pairs.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

}  // namespace graspd

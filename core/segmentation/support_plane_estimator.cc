#include "core/segmentation/support_plane_estimator.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

namespace graspd {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<std::uint32_t> CollectInliers(const std::vector<Eigen::Vector3f>& pts,
                                          const Plane& plane, float threshold) {
  std::vector<std::uint32_t> inliers;
  inliers.reserve(pts.size() / 2);
  const Eigen::Vector3f n = plane.normal.cast<float>();
  const auto d = static_cast<float>(plane.d);
  for (std::uint32_t i = 0; i < pts.size(); ++i) {
    if (std::abs(n.dot(pts[i]) + d) <= threshold) inliers.push_back(i);
  }
  return inliers;
}

}  // namespace

std::optional<Plane> FitPlaneLeastSquares(const std::vector<Eigen::Vector3f>& points,
                                          const std::vector<std::uint32_t>& indices) {
  if (indices.size() < 3) return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (auto i : indices) mean += points[i].cast<double>();
  mean /= static_cast<double>(indices.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (auto i : indices) {
    const Eigen::Vector3d q = points[i].cast<double>() - mean;
    cov.noalias() += q * q.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  if (eig.info() != Eigen::Success) return std::nullopt;
  // Collinear points: the two smallest eigenvalues vanish together.
  if (eig.eigenvalues()(1) <= 1e-12 * std::max(1.0, eig.eigenvalues()(2))) return std::nullopt;
  Plane plane;
  plane.normal = eig.eigenvectors().col(0).normalized();
  plane.d = -plane.normal.dot(mean);
  return plane;
}

std::optional<SupportPlaneResult> EstimateSupportPlane(const SampledPoints& input,
                                                       const SupportPlaneConfig& config,
                                                       const Eigen::Vector3d& viewpoint) {
  const auto& pts = input.points;
  const std::size_t n = pts.size();
  if (n < 3) return std::nullopt;
  std::mt19937_64 rng(config.seed);
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);

  std::vector<std::uint32_t> subset;
  const std::size_t subset_size = std::min<std::size_t>(n, config.scoring_subset);
  subset.reserve(subset_size);
  if (subset_size == n) {
    for (std::uint32_t i = 0; i < n; ++i) subset.push_back(i);
  } else {
    for (std::size_t k = 0; k < subset_size; ++k)
      subset.push_back(static_cast<std::uint32_t>(pick(rng)));
  }

  const auto threshold = static_cast<float>(config.distance_threshold_m);
  const double min_abs_cos = config.gravity ? std::cos(config.max_tilt_deg * kPi / 180.0) : -1.0;
  Eigen::Vector3f best_n = Eigen::Vector3f::Zero();
  float best_d = 0;
  std::size_t best_score = 0;
  int iterations = config.max_iterations;
  for (int it = 0; it < iterations; ++it) {
    const Eigen::Vector3f& a = pts[pick(rng)];
    const Eigen::Vector3f& b = pts[pick(rng)];
    const Eigen::Vector3f& c = pts[pick(rng)];
    Eigen::Vector3f normal = (b - a).cross(c - a);
    const float norm = normal.norm();
    if (!(norm > 1e-9f)) continue;
    normal /= norm;
    if (config.gravity && std::abs(normal.cast<double>().dot(*config.gravity)) < min_abs_cos) {
      continue;
    }
    const float d = -normal.dot(a);
    std::size_t score = 0;
    for (auto i : subset) score += std::abs(normal.dot(pts[i]) + d) <= threshold ? 1 : 0;
    if (score > best_score) {
      best_score = score;
      best_n = normal;
      best_d = d;
      // Adaptive stop: iterations needed to draw one all-inlier triple with
      // the requested confidence at the best inlier ratio seen so far.
      const double w = static_cast<double>(score) / static_cast<double>(subset.size());
      const double p_good = w * w * w;
      if (p_good > 0.999999) {
        iterations = it + 1;
      } else if (p_good > 0) {
        const double needed = std::log(1.0 - config.confidence) / std::log(1.0 - p_good);
        iterations = std::min(config.max_iterations, static_cast<int>(std::ceil(needed)) + it + 1);
      }
    }
  }
  if (best_score == 0) return std::nullopt;

  Plane plane;
  plane.normal = best_n.cast<double>();
  plane.d = best_d;
  std::vector<std::uint32_t> inliers = CollectInliers(pts, plane, threshold);
  for (int r = 0; r < config.refine_iterations; ++r) {
    std::optional<Plane> refined = FitPlaneLeastSquares(pts, inliers);
    if (!refined) break;
    if (config.gravity && std::abs(refined->normal.dot(*config.gravity)) < min_abs_cos) break;
    std::vector<std::uint32_t> refined_inliers = CollectInliers(pts, *refined, threshold);
    if (refined_inliers.size() < inliers.size()) break;
    plane = *refined;
    inliers = std::move(refined_inliers);
  }
  if (inliers.size() < 3) return std::nullopt;

  // Orient: against gravity when known, else towards the sensor.
  const bool flip =
      config.gravity ? plane.normal.dot(*config.gravity) > 0 : plane.SignedDistance(viewpoint) < 0;
  if (flip) {
    plane.normal = -plane.normal;
    plane.d = -plane.d;
  }
  return SupportPlaneResult{plane, std::move(inliers)};
}

}  // namespace graspd

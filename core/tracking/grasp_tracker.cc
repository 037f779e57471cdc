#include "core/tracking/grasp_tracker.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <utility>

#include <Eigen/Eigenvalues>

namespace graspd {
namespace {

bool IsRigid(const Pose& X) {
  if (!X.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = X.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-3 &&
         R.determinant() > 0.0;
}

// The same parallel-jaw grasp turned by pi about its approach axis z, the one
// whose closing axis x points the way `reference` does.
Eigen::Matrix3d AlignJaws(const Eigen::Matrix3d& R, const Eigen::Matrix3d& reference) {
  if (R.col(0).dot(reference.col(0)) >= 0.0) return R;
  Eigen::Matrix3d flipped = R;
  flipped.col(0) = -R.col(0);
  flipped.col(1) = -R.col(1);
  return flipped;
}

// Markley's average: the dominant eigenvector of sum q q^T, which is
// insensitive to the quaternions' signs; the result is signed like the
// reference.
Eigen::Quaterniond AverageRotation(const std::deque<Grasp>& grasps, std::size_t first,
                                   const Eigen::Matrix3d& reference) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (std::size_t i = first; i < grasps.size(); ++i) {
    const Eigen::Quaterniond q(AlignJaws(grasps[i].X_FG.linear(), reference));
    const Eigen::Vector4d v = q.normalized().coeffs();
    M += v * v.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(M);
  Eigen::Vector4d mean = solver.eigenvectors().col(3);  // eigenvalues ascending
  const Eigen::Quaterniond q_ref(reference);
  if (mean.dot(q_ref.coeffs()) < 0.0) mean = -mean;
  Eigen::Quaterniond q;
  q.coeffs() = mean;
  return q.normalized();
}

}  // namespace

const char* TrackStateName(TrackState state) {
  switch (state) {
    case TrackState::kAcquiring:
      return "acquiring";
    case TrackState::kTracking:
      return "tracking";
    case TrackState::kLost:
      return "lost";
  }
  return "unknown";
}

MaybeError ValidateGraspTrackerConfig(const GraspTrackerConfig& config) {
  if (config.far_window < 1) return InvalidArgument("far_window", "must be at least 1");
  if (config.near_window < 1) return InvalidArgument("near_window", "must be at least 1");
  if (!std::isfinite(config.near_distance_m) || config.near_distance_m < 0.0) {
    return InvalidArgument("near_distance_m", "must be finite and non-negative");
  }
  if (config.seen_window < 1) return InvalidArgument("seen_window", "must be at least 1");
  if (config.min_seen < 1) return InvalidArgument("min_seen", "must be at least 1");
  if (config.min_seen > config.seen_window) {
    return InvalidArgument("min_seen", "must not exceed seen_window");
  }
  return std::nullopt;
}

struct GraspTracker::State {
  std::deque<bool> seen;     // the last seen_window frames, oldest first
  std::deque<Grasp> grasps;  // the last max(far, near) sightings, oldest first
  std::size_t frames = 0;
  double last_time_s = -std::numeric_limits<double>::infinity();
  TrackState state = TrackState::kAcquiring;
};

GraspTracker::GraspTracker(GraspTrackerConfig config)
    : config_(config), state_(std::make_unique<State>()) {}
GraspTracker::~GraspTracker() = default;
GraspTracker::GraspTracker(GraspTracker&&) noexcept = default;
GraspTracker& GraspTracker::operator=(GraspTracker&&) noexcept = default;

void GraspTracker::Reset() { state_ = std::make_unique<State>(); }

Result<TrackUpdate> GraspTracker::Add(const TrackedFrame& frame) {
  if (MaybeError error = ValidateGraspTrackerConfig(config_)) {
    error->field = "config." + error->field;
    return *std::move(error);
  }
  if (!std::isfinite(frame.time_s)) return InvalidArgument("frame.time_s", "must be finite");
  if (frame.time_s < state_->last_time_s) {
    return InvalidArgument("frame.time_s", "goes backwards");
  }
  if (frame.camera_to_table_m < 0.0) {
    return InvalidArgument("frame.camera_to_table_m", "must not be negative");
  }
  if (frame.best_grasp_W) {
    if (!IsRigid(frame.best_grasp_W->X_FG)) {
      return InvalidArgument("frame.best_grasp", "pose is not a finite rigid transform");
    }
    if (!std::isfinite(frame.best_grasp_W->opening_m)) {
      return InvalidArgument("frame.best_grasp", "opening is not finite");
    }
  }

  State& s = *state_;
  s.last_time_s = frame.time_s;
  ++s.frames;
  s.seen.push_back(frame.best_grasp_W.has_value());
  while (s.seen.size() > static_cast<std::size_t>(config_.seen_window)) s.seen.pop_front();
  if (frame.best_grasp_W) {
    s.grasps.push_back(*frame.best_grasp_W);
    const auto keep = static_cast<std::size_t>(std::max(config_.far_window, config_.near_window));
    while (s.grasps.size() > keep) s.grasps.pop_front();
  }

  TrackUpdate update;
  update.frames = s.frames;
  // NaN (unknown) compares false: far.
  const bool near = frame.camera_to_table_m < config_.near_distance_m;
  update.window = near ? config_.near_window : config_.far_window;
  update.seen_in_window = static_cast<int>(std::count(s.seen.begin(), s.seen.end(), true));

  const bool enough = update.seen_in_window >= config_.min_seen;
  const bool full = s.seen.size() >= static_cast<std::size_t>(config_.seen_window);
  TrackState next = s.state;
  if (enough) {
    next = TrackState::kTracking;
  } else if (full || s.state != TrackState::kAcquiring) {
    next = TrackState::kLost;
  }
  // The sightings before a loss describe where the target was, not where it
  // is: the average after recovery starts from the new sightings only.
  if (next == TrackState::kLost && s.state != TrackState::kLost) {
    s.grasps.clear();
    if (frame.best_grasp_W) s.grasps.push_back(*frame.best_grasp_W);
  }
  s.state = next;
  update.state = next;
  if (next == TrackState::kLost || s.grasps.empty()) return update;

  const std::size_t count = std::min(s.grasps.size(), static_cast<std::size_t>(update.window));
  const std::size_t first = s.grasps.size() - count;
  const Grasp& latest = s.grasps.back();
  const Eigen::Matrix3d reference = latest.X_FG.linear();

  Grasp averaged = latest;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double opening = 0.0, score = 0.0;
  for (std::size_t i = first; i < s.grasps.size(); ++i) {
    position += s.grasps[i].X_FG.translation();
    opening += s.grasps[i].opening_m;
    score += s.grasps[i].score;
  }
  const double n = static_cast<double>(count);
  averaged.X_FG = Pose::Identity();
  averaged.X_FG.linear() = AverageRotation(s.grasps, first, reference).toRotationMatrix();
  averaged.X_FG.translation() = position / n;
  averaged.opening_m = opening / n;
  averaged.score = score / n;
  averaged.image_grasp.reset();  // drawn for one frame, not for the average
  update.averaged_W = std::move(averaged);
  update.averaged_count = static_cast<int>(count);
  return update;
}

}  // namespace graspd

#include "core/arms/arm_selector.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <utility>

namespace graspd {
namespace {

std::string FormatPoint(const Eigen::Vector3d& p) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
  return buf;
}

bool PoseIsFinite(const Pose& X) { return X.matrix().allFinite(); }

// The best-ranked grasp `arm` reaches, or empty with the reason the best one
// failed (the one a person would look at first).
std::optional<std::size_t> FirstReachable(const ArmDescription& arm,
                                          const std::vector<Grasp>& grasps_W, std::string* reason) {
  if (!arm.reachable) {
    *reason = "no reachability test";
    return std::nullopt;
  }
  std::string first_why;
  for (std::size_t g = 0; g < grasps_W.size(); ++g) {
    std::string why;
    bool ok = false;
    if (!PoseIsFinite(grasps_W[g].X_FG)) {
      why = "non-finite grasp pose";
    } else {
      ok = arm.reachable(grasps_W[g].X_FG, &why);
    }
    if (ok) return g;
    if (g == 0) first_why = why.empty() ? "unreachable" : why;
  }
  *reason = "none of " + std::to_string(grasps_W.size()) +
            " grasps reachable (best-ranked: " + first_why + ")";
  return std::nullopt;
}

}  // namespace

ReachabilityTest WorkspaceSphere(const Eigen::Vector3d& center_W, double radius_m) {
  return [center_W, radius_m](const Pose& X_WG, std::string* why) {
    const double distance = (X_WG.translation() - center_W).norm();
    if (distance <= radius_m) return true;
    if (why != nullptr) {
      char buf[128];
      std::snprintf(buf, sizeof(buf), "grasp %.3f m from the workspace centre, beyond %.3f m",
                    distance, radius_m);
      *why = buf;
    }
    return false;
  };
}

ReachabilityTest WorkspaceBox(const AxisAlignedBox& box_W) {
  return [box_W](const Pose& X_WG, std::string* why) {
    const Eigen::Vector3d p = X_WG.translation();
    const bool inside =
        (p.array() >= box_W.min_m.array()).all() && (p.array() <= box_W.max_m.array()).all();
    if (inside) return true;
    if (why != nullptr) {
      *why = "grasp at " + FormatPoint(p) + " outside the workspace box " +
             FormatPoint(box_W.min_m) + " - " + FormatPoint(box_W.max_m);
    }
    return false;
  };
}

ArmChoice ChooseArm(const std::vector<ArmDescription>& arms, const std::vector<Grasp>& grasps_W) {
  ArmChoice choice;
  if (arms.empty()) {
    choice.reason = "no arms given";
    return choice;
  }
  if (grasps_W.empty()) {
    choice.reason = "no grasps to execute";
    return choice;
  }
  // The mean of the finite grasp positions; the hands are ranked by their
  // distance to it, so a stray non-finite grasp must not poison the ranking.
  Eigen::Vector3d mean_W = Eigen::Vector3d::Zero();
  std::size_t finite = 0;
  for (const Grasp& g : grasps_W) {
    if (!PoseIsFinite(g.X_FG)) continue;
    mean_W += g.X_FG.translation();
    ++finite;
  }
  if (finite > 0) mean_W /= static_cast<double>(finite);

  std::vector<double> distance(arms.size());
  for (std::size_t a = 0; a < arms.size(); ++a) {
    const Eigen::Vector3d hand_W = arms[a].X_WHand.translation();
    distance[a] =
        hand_W.allFinite() ? (hand_W - mean_W).norm() : std::numeric_limits<double>::infinity();
  }
  std::vector<std::size_t> order(arms.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&distance](std::size_t a, std::size_t b) { return distance[a] < distance[b]; });

  for (const std::size_t a : order) {
    ArmAttempt attempt;
    attempt.arm = arms[a].name;
    attempt.hand_distance_m = distance[a];
    const std::optional<std::size_t> grasp = FirstReachable(arms[a], grasps_W, &attempt.reason);
    attempt.reachable = grasp.has_value();
    choice.attempts.push_back(std::move(attempt));
    if (grasp) {
      choice.arm_index = a;
      choice.grasp_index = grasp;
      return choice;
    }
  }
  for (const ArmAttempt& attempt : choice.attempts) {
    if (!choice.reason.empty()) choice.reason += "; ";
    choice.reason += "arm '" + attempt.arm + "': " + attempt.reason;
  }
  return choice;
}

}  // namespace graspd

#pragma once
// Which arm executes a grasp (pipeline B's rule, docs/architecture.md,
// Pipeline B and robot_bridge/): the
// arm whose hand is closest to the mean of the grasp positions; if it cannot
// reach (its reachability test fails for every grasp), the other(s) in order of
// hand distance; if none can, no arm, with each arm's reason. Frames: world W.
// A grasp with a non-finite pose is unreachable for every arm (and left out of
// the mean); an arm without a reachability test reaches nothing. Thread-safe
// if the reachability tests are.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/common/geometry.h"
#include "core/grasp/grasp.h"

namespace graspd {

// Whether an arm can place its hand at grasp pose X_WG; on false, `why` (when
// not null) says why.
using ReachabilityTest = std::function<bool(const Pose& X_WG, std::string* why)>;

// A ball of `radius_m` around `center_W` (e.g. the arm's base) in which grasp
// origins are reachable.
ReachabilityTest WorkspaceSphere(const Eigen::Vector3d& center_W, double radius_m);
// An axis-aligned box in W in which grasp origins are reachable.
ReachabilityTest WorkspaceBox(const AxisAlignedBox& box_W);

struct ArmDescription {
  std::string name;
  Pose X_WBase = Pose::Identity();
  Pose X_WHand = Pose::Identity();  // the hand's current pose
  ReachabilityTest reachable;       // required
};

struct ArmAttempt {
  std::string arm;
  double hand_distance_m = 0.0;  // hand to the mean grasp position
  bool reachable = false;
  std::string reason;  // why not, when not: the best-ranked grasp's reason
};

struct ArmChoice {
  std::optional<std::size_t> arm_index;    // into the arms given; empty when none can
  std::optional<std::size_t> grasp_index;  // the best-ranked grasp that arm reaches
  std::vector<ArmAttempt> attempts;        // in the order tried
  std::string reason;                      // when no arm can: every arm's reason
};

// Grasps ranked best first, in W. No grasps or no arms: no arm, with a reason.
ArmChoice ChooseArm(const std::vector<ArmDescription>& arms, const std::vector<Grasp>& grasps_W);

}  // namespace graspd

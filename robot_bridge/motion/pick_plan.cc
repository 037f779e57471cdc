#include "robot_bridge/motion/pick_plan.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "robot_bridge/motion/trajectory_planner.h"

namespace graspd {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Pre-grasp IK solutions tried per grasp orientation (the 8 branches).
constexpr std::size_t kMaxPregraspCandidates = 8;

Pose RaisedInWorld(const Pose& X_WT, double dz) {
  Pose raised = X_WT;
  raised.translation().z() += dz;
  return raised;
}

double MaxJointDifference(const JointVector& a, const JointVector& b) {
  double m = 0;
  for (int j = 0; j < 6; ++j) m = std::max(m, std::abs(a[j] - b[j]));
  return m;
}

bool SameModTwoPi(const JointVector& a, const JointVector& b) {
  for (int j = 0; j < 6; ++j) {
    if (std::abs(std::remainder(a[j] - b[j], 2 * kPi)) > 1e-6) return false;
  }
  return true;
}

ArmSafetyConfig Holding(const ArmSafetyConfig& safety, const std::optional<ToolPart>& held) {
  ArmSafetyConfig holding = safety;
  if (held) holding.tool_parts.push_back(*held);
  return holding;
}

class Planner {
 public:
  Planner(const PickJobSpec& job, const ArmSafetyConfig& safety)
      : job_(job), safety_(safety), caps_(EffectiveCaps(safety)) {}

  // The pre-grasp's solutions, nearest q_now first, one per branch.
  std::vector<JointVector> PregraspCandidates(const Pose& X_WT_pre,
                                              const JointVector& q_now) const {
    std::vector<JointVector> all =
        UrInverseKinematics(safety_.X_WBase.inverse() * X_WT_pre * safety_.X_FT.inverse(),
                            safety_.joint_limits, safety_.dh);
    std::stable_sort(all.begin(), all.end(), [&](const JointVector& a, const JointVector& b) {
      return MaxJointDifference(a, q_now) < MaxJointDifference(b, q_now);
    });
    std::vector<JointVector> distinct;
    for (const JointVector& q : all) {
      if (distinct.size() == kMaxPregraspCandidates) break;
      if (std::none_of(distinct.begin(), distinct.end(),
                       [&](const JointVector& d) { return SameModTwoPi(d, q); })) {
        distinct.push_back(q);
      }
    }
    return distinct;
  }

  Result<PickPlan> Plan(const Pose& X_WG, const std::optional<Pose>& place_W,
                        const std::optional<ToolPart>& held, const JointVector& q_now,
                        const JointVector& q_pre, PickPlan plan) const {
    const ArmSafetyConfig holding = Holding(safety_, held);
    Result<JointTrajectory> to_pre = PlanJointMove(q_now, q_pre, safety_, caps_, job_.speed_scale);
    if (!to_pre.ok()) return Named("pregrasp", to_pre.error());
    plan.to_pregrasp = std::move(to_pre).value();
    if (MaybeError e = Check(plan.to_pregrasp, "pregrasp", q_now, safety_)) return *e;

    Result<JointTrajectory> approach = Linear(plan.to_pregrasp.back().q, X_WG, "approach", safety_);
    if (!approach.ok()) return approach.error();
    plan.approach = std::move(approach).value();
    plan.retreat = Reversed(plan.approach);
    if (MaybeError e = Check(plan.retreat, "retreat", plan.approach.back().q, safety_)) return *e;

    Result<JointTrajectory> lift =
        Linear(plan.approach.back().q, RaisedInWorld(X_WG, job_.lift_m), "lift", holding);
    if (!lift.ok()) return lift.error();
    plan.lift = std::move(lift).value();
    if (!place_W) return plan;

    plan.place = true;
    const Pose X_WT_above = RaisedInWorld(*place_W, job_.lift_m);
    const std::optional<JointVector> q_above =
        UrNearestInverseKinematics(safety_.X_WBase.inverse() * X_WT_above * safety_.X_FT.inverse(),
                                   plan.lift.back().q, safety_.joint_limits, safety_.dh);
    if (!q_above) {
      return InvalidArgument("place_above", "no inverse kinematics solution within joint limits");
    }
    Result<JointTrajectory> to_above =
        PlanJointMove(plan.lift.back().q, *q_above, safety_, caps_, job_.speed_scale);
    if (!to_above.ok()) return Named("place_above", to_above.error());
    plan.to_above_place = std::move(to_above).value();
    if (MaybeError e = Check(plan.to_above_place, "place_above", plan.lift.back().q, holding)) {
      return *e;
    }
    Result<JointTrajectory> down =
        Linear(plan.to_above_place.back().q, *place_W, "place_down", holding);
    if (!down.ok()) return down.error();
    plan.place_down = std::move(down).value();
    plan.place_up = Reversed(plan.place_down);
    if (MaybeError e = Check(plan.place_up, "place_retreat", plan.place_down.back().q, safety_)) {
      return *e;
    }
    return plan;
  }

 private:
  static Error Named(const char* segment, const Error& error) {
    return InvalidArgument(segment, error.message);
  }
  // From the joints the previous segment ends at (the arm's, for the first).
  MaybeError Check(const JointTrajectory& t, const char* segment, const JointVector& q_from,
                   const ArmSafetyConfig& safety) const {
    return CheckTrajectory(t, safety, caps_, q_from, segment);
  }
  // Planned from q_from and checked from it.
  Result<JointTrajectory> Linear(const JointVector& q_from, const Pose& X_WT, const char* segment,
                                 const ArmSafetyConfig& safety) const {
    Result<JointTrajectory> move = PlanLinearMove(q_from, X_WT, safety_, caps_, job_.speed_scale);
    if (!move.ok()) return Named(segment, move.error());
    if (MaybeError e = Check(*move, segment, q_from, safety)) return *e;
    return move;
  }

  const PickJobSpec& job_;
  const ArmSafetyConfig& safety_;
  MotionCaps caps_;
};

}  // namespace

ToolPart HeldObjectPart(const OrientedBox& box_W, const Pose& X_WG) {
  ToolPart part;
  part.name = "held object";
  part.X_TP = X_WG.inverse() * box_W.X_FB;
  part.size_m = box_W.size_m;
  part.rests_on_table = true;
  return part;
}

MaybeError CheckPickPlan(const PickPlan& plan, const JointVector& q_now,
                         const ArmSafetyConfig& safety, const std::optional<ToolPart>& held) {
  const MotionCaps caps = EffectiveCaps(safety);
  const ArmSafetyConfig holding = Holding(safety, held);
  struct Segment {
    const JointTrajectory* trajectory;
    const char* name;
    const JointTrajectory* after;  // the segment it starts from; nullptr = the arm's joints
    const ArmSafetyConfig* safety;
  };
  std::vector<Segment> segments = {{&plan.to_pregrasp, "pregrasp", nullptr, &safety},
                                   {&plan.approach, "approach", &plan.to_pregrasp, &safety},
                                   {&plan.retreat, "retreat", &plan.approach, &safety},
                                   {&plan.lift, "lift", &plan.approach, &holding}};
  if (plan.place) {
    segments.push_back({&plan.to_above_place, "place_above", &plan.lift, &holding});
    segments.push_back({&plan.place_down, "place_down", &plan.to_above_place, &holding});
    segments.push_back({&plan.place_up, "place_retreat", &plan.place_down, &safety});
  }
  for (const Segment& segment : segments) {
    if (segment.after != nullptr && segment.after->empty()) {
      return InvalidArgument(segment.name, "follows an empty segment");
    }
    const JointVector& q_from = segment.after == nullptr ? q_now : segment.after->back().q;
    if (MaybeError e =
            CheckTrajectory(*segment.trajectory, *segment.safety, caps, q_from, segment.name)) {
      return e;
    }
  }
  return std::nullopt;
}

Result<PickPlan> PlanPick(const PickJobSpec& job, const Grasp& grasp, const JointVector& q_now,
                          const ArmSafetyConfig& safety, const GripperRange& gripper) {
  if (MaybeError e = CheckPose(grasp.X_FG, "X_WG")) return *e;
  PickPlan base;
  base.opening_m = grasp.opening_m > 0
                       ? std::clamp(grasp.opening_m, gripper.min_width_m, gripper.max_width_m)
                       : gripper.max_width_m;
  base.force_n = std::clamp(job.grip_force_n > 0 ? job.grip_force_n : grasp.force_n,
                            gripper.min_force_n, gripper.max_force_n);

  // Every target the tool stops at must be a safe place for it; no IK branch
  // can change that, so this fails fast before any planning.
  const Pose& X_WG_given = grasp.X_FG;
  std::vector<std::pair<const char*, Eigen::Vector3d>> stops = {
      {"pregrasp", (X_WG_given * Eigen::Translation3d(0, 0, -job.pregrasp_m)).translation()},
      {"grasp", X_WG_given.translation()},
      {"lift", X_WG_given.translation() + Eigen::Vector3d(0, 0, job.lift_m)}};
  if (job.place_W) {
    stops.push_back(
        {"place_above", job.place_W->translation() + Eigen::Vector3d(0, 0, job.lift_m)});
    stops.push_back({"place", job.place_W->translation()});
  }
  for (const auto& [name, p_W] : stops) {
    if (MaybeError e = CheckToolCentre(safety, p_W, name)) return *e;
  }

  const Planner planner(job, safety);
  std::optional<Error> first_error;
  // A parallel jaw grasps the same way turned half a turn about the approach;
  // the place pose turns with it so the object lands where it was asked to.
  const Eigen::AngleAxisd half_turn(kPi, Eigen::Vector3d::UnitZ());
  for (const bool turned : {false, true}) {
    const Pose X_WG = turned ? Pose(grasp.X_FG * half_turn) : grasp.X_FG;
    std::optional<Pose> place_W = job.place_W;
    if (place_W && turned) place_W = Pose(*place_W * half_turn);
    const Pose X_WT_pre = X_WG * Eigen::Translation3d(0, 0, -job.pregrasp_m);
    std::optional<ToolPart> held;
    if (job.object_box_W && grasp.object_id == job.object_box_id) {
      held = HeldObjectPart(*job.object_box_W, X_WG);
    }
    for (const JointVector& q_pre : planner.PregraspCandidates(X_WT_pre, q_now)) {
      Result<PickPlan> plan = planner.Plan(X_WG, place_W, held, q_now, q_pre, base);
      // Planned segment by segment; checked once more as one whole, in order.
      if (plan.ok()) {
        if (MaybeError e = CheckPickPlan(*plan, q_now, safety, held)) {
          if (!first_error) first_error = *e;
          continue;
        }
        return plan;
      }
      if (!first_error) first_error = plan.error();
    }
  }
  if (!first_error) {
    return InvalidArgument("pregrasp", "no inverse kinematics solution within joint limits");
  }
  return *first_error;
}

}  // namespace graspd

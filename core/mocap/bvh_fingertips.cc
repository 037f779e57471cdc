// FingertipPositions and DefaultFingerTipJoints.
#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/mocap/bvh.h"

namespace graspd {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Where the tip sits in the tip joint's own frame J, in file units.
Eigen::Vector3d TipOffset_J(const BvhJoint& joint, double fraction) {
  if (joint.end_site && joint.end_site->squaredNorm() > 0) return *joint.end_site;
  // A virtual End Site continuing the joint's own bone.
  return fraction * joint.offset;
}

}  // namespace

std::vector<std::string> DefaultFingerTipJoints(const BvhMotion& motion) {
  std::vector<bool> has_child(motion.joints.size(), false);
  for (const BvhJoint& j : motion.joints) {
    if (j.parent >= 0) has_child[static_cast<std::size_t>(j.parent)] = true;
  }
  std::vector<std::string> tips;
  for (const char* finger : {"thumb", "index", "mid"}) {
    for (std::size_t i = 0; i < motion.joints.size(); ++i) {
      if (!has_child[i] && Lower(motion.joints[i].name).find(finger) != std::string::npos) {
        tips.push_back(motion.joints[i].name);
        break;
      }
    }
  }
  return tips;
}

Result<FingertipTrack> FingertipPositions(const BvhMotion& motion,
                                          const FingertipOptions& options) {
  const std::string field = "fingertip_options";
  if (motion.joints.empty() ||
      motion.values.size() != motion.num_frames * motion.channels_per_frame) {
    return InvalidArgument("motion", "no joints, or values do not hold num_frames rows");
  }
  if (!(std::isfinite(options.extrapolation_fraction) && options.extrapolation_fraction >= 0)) {
    return InvalidArgument(field + ".extrapolation_fraction", "must be finite and >= 0");
  }
  if (!(std::isfinite(options.metres_per_unit) && options.metres_per_unit > 0)) {
    return InvalidArgument(field + ".metres_per_unit", "must be finite and > 0");
  }
  FingertipTrack track;
  track.tip_joints =
      options.tip_joints.empty() ? DefaultFingerTipJoints(motion) : options.tip_joints;
  if (track.tip_joints.empty()) {
    return InvalidArgument(field + ".tip_joints",
                           "none given and no thumb/index/middle chains found by name");
  }
  std::vector<std::size_t> index;
  std::vector<Eigen::Vector3d> offsets_J;
  for (std::size_t i = 0; i < track.tip_joints.size(); ++i) {
    const auto it = std::find_if(motion.joints.begin(), motion.joints.end(),
                                 [&](const BvhJoint& j) { return j.name == track.tip_joints[i]; });
    if (it == motion.joints.end()) {
      return InvalidArgument(field + ".tip_joints[" + std::to_string(i) + "]",
                             "no joint named \"" + track.tip_joints[i] + "\"");
    }
    index.push_back(static_cast<std::size_t>(it - motion.joints.begin()));
    offsets_J.push_back(TipOffset_J(*it, options.extrapolation_fraction) * options.metres_per_unit);
  }
  track.frame_time_s = motion.frame_time_s;
  track.positions.reserve(motion.num_frames);
  for (std::size_t k = 0; k < motion.num_frames; ++k) {
    const std::vector<Pose> X_WJ = JointPoses(motion, k, options.metres_per_unit);
    const Pose X_FW = options.relative_to_root ? X_WJ.front().inverse() : Pose::Identity();
    std::vector<Eigen::Vector3d> tips;
    tips.reserve(index.size());
    for (std::size_t i = 0; i < index.size(); ++i) {
      tips.push_back(X_FW * (X_WJ[index[i]] * offsets_J[i]));
    }
    track.positions.push_back(std::move(tips));
  }
  return track;
}

}  // namespace graspd

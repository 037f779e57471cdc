// JointPoses and RootPoses: BVH forward kinematics.
#include <cmath>

#include "core/mocap/bvh.h"

namespace graspd {
namespace {

// X_PJ of `joint` in `frame`, lengths scaled to metres (or kept in file units).
Pose LocalPose(const BvhMotion& motion, const BvhJoint& joint, std::size_t frame, double scale) {
  const double* values =
      motion.values.data() + frame * motion.channels_per_frame + joint.first_channel;
  Eigen::Vector3d translation = joint.offset;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  for (std::size_t c = 0; c < joint.channels.size(); ++c) {
    const double v = values[c];
    const double radians = v * M_PI / 180.0;
    switch (joint.channels[c]) {
      case BvhChannel::kXposition:
        translation.x() += v;
        break;
      case BvhChannel::kYposition:
        translation.y() += v;
        break;
      case BvhChannel::kZposition:
        translation.z() += v;
        break;
      case BvhChannel::kXrotation:
        rotation = rotation * Eigen::AngleAxisd(radians, Eigen::Vector3d::UnitX());
        break;
      case BvhChannel::kYrotation:
        rotation = rotation * Eigen::AngleAxisd(radians, Eigen::Vector3d::UnitY());
        break;
      case BvhChannel::kZrotation:
        rotation = rotation * Eigen::AngleAxisd(radians, Eigen::Vector3d::UnitZ());
        break;
    }
  }
  Pose X_PJ = Pose::Identity();
  X_PJ.linear() = rotation;
  X_PJ.translation() = translation * scale;
  return X_PJ;
}

}  // namespace

std::vector<Pose> JointPoses(const BvhMotion& motion, std::size_t frame, double metres_per_unit) {
  GRASPD_CHECK_MSG(frame < motion.num_frames, "JointPoses: frame out of range");
  GRASPD_CHECK_MSG(motion.values.size() == motion.num_frames * motion.channels_per_frame,
                   "JointPoses: values do not hold num_frames rows");
  std::vector<Pose> X_WJ(motion.joints.size());
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    const BvhJoint& joint = motion.joints[j];
    const Pose X_PJ = LocalPose(motion, joint, frame, metres_per_unit);
    X_WJ[j] = joint.parent < 0 ? X_PJ : X_WJ[static_cast<std::size_t>(joint.parent)] * X_PJ;
  }
  return X_WJ;
}

std::vector<Pose> RootPoses(const BvhMotion& motion, double metres_per_unit) {
  std::vector<Pose> X_WR;
  if (motion.joints.empty()) return X_WR;
  GRASPD_CHECK_MSG(motion.values.size() == motion.num_frames * motion.channels_per_frame,
                   "RootPoses: values do not hold num_frames rows");
  X_WR.reserve(motion.num_frames);
  for (std::size_t k = 0; k < motion.num_frames; ++k) {
    X_WR.push_back(LocalPose(motion, motion.joints.front(), k, metres_per_unit));
  }
  return X_WR;
}

}  // namespace graspd

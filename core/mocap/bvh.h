#pragma once
// Biovision Hierarchy (BVH) motion capture: a joint tree with per-frame
// channel values, its forward kinematics, fingertips of a hand skeleton and
// the pose track of a rigid object recorded as a one-joint skeleton.
//
// Frames and units. W is the BVH world frame (the root's parent). Lengths are
// in the file's unit times `metres_per_unit` (1.0 keeps the file's unit: the
// Leap Motion files are in millimetres, so 0.001; the ManipNet files appear to
// be in decimetres, so 0.1). Joint J's local transform is
//   X_PJ = Translation(offset + (Xposition, Yposition, Zposition)) * R,
// R the product of the rotation channels in the order the CHANNELS line lists
// them (e.g. "Zrotation Xrotation Yrotation" gives Rz * Rx * Ry; degrees),
// missing position channels counting as 0; X_WJ = X_WP * X_PJ.
//
// Frame k is at time k * frame_time_s. Thread-safe (plain values, no state).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/common/geometry.h"
#include "core/common/result.h"

namespace graspd {

enum class BvhChannel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

struct BvhJoint {
  std::string name;
  int parent = -1;                                   // index into BvhMotion::joints; -1 for a root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // from the parent, file units
  std::vector<BvhChannel> channels;                  // as listed
  std::size_t first_channel = 0;                     // column of channels[0] in each frame's values
  std::optional<Eigen::Vector3d> end_site;           // End Site offset in J, file units
};

struct BvhMotion {
  std::vector<BvhJoint> joints;  // file order: every parent before its children
  double frame_time_s = 0;
  std::size_t num_frames = 0;          // rows read: declared_frames, or one more (see ReadBvh)
  std::size_t declared_frames = 0;     // the Frames header
  std::size_t channels_per_frame = 0;  // sum of joints[i].channels.size()
  std::vector<double> values;          // num_frames x channels_per_frame, row-major
};

// Parses HIERARCHY (one or more ROOTs, JOINT, End Site, OFFSET, CHANNELS) and
// MOTION (Frames, Frame Time, then Frames rows of numbers). Rows may be split
// or joined across lines; the total count must be Frames x channels, or one
// whole row more: the Leap Motion files write Frames + 1 rows, the first all
// zeros (a rest pose); that row is kept (num_frames = Frames + 1) and callers
// that want only recorded frames skip it.
// INVALID_ARGUMENT naming "<field_prefix>" with "line N: ..." in the message
// for truncation, unbalanced braces, an unknown channel name, a CHANNELS count
// that does not match the names, a non-numeric or non-finite value, a
// Frames count above 10^7, a non-positive Frame Time, or a value count that
// differs from Frames x channels. Never crashes; memory stays within a small
// multiple of the input size.
Result<BvhMotion> ReadBvh(std::string_view bytes, const std::string& field_prefix = "bvh");

// X_WJ for every joint (indexed like motion.joints) at `frame`
// (< num_frames; checked with GRASPD_CHECK).
std::vector<Pose> JointPoses(const BvhMotion& motion, std::size_t frame,
                             double metres_per_unit = 1.0);

// The first root's pose X_WR in every frame: the track of a rigid object
// recorded as a one-joint skeleton (ManipNet's cup1.bvh).
std::vector<Pose> RootPoses(const BvhMotion& motion, double metres_per_unit = 1.0);

struct FingertipOptions {
  // Joints whose tips to report, in this order; empty means
  // DefaultFingerTipJoints(motion).
  std::vector<std::string> tip_joints;
  // When a tip joint has no End Site or a zero-length one, the tip is placed
  // beyond the joint along its own bone (the offset from its parent, turned
  // by the joint's own rotation, as a virtual End Site) at this fraction of
  // that bone's length. 0.75: a distal phalanx plus finger pad is about three
  // quarters of the middle phalanx (of the proximal one for the thumb).
  double extrapolation_fraction = 0.75;
  double metres_per_unit = 1.0;
  // Express the tips in the first root's frame R (p_RT) instead of W (p_WT):
  // a glove reports fingertips relative to the hand.
  bool relative_to_root = false;
};

struct FingertipTrack {
  std::vector<std::string> tip_joints;  // the joints used, in column order
  double frame_time_s = 0;
  // positions[k][i]: tip of tip_joints[i] at frame k (W or R, see options).
  std::vector<std::vector<Eigen::Vector3d>> positions;
};

// Fingertip positions for every frame. INVALID_ARGUMENT naming
// "fingertip_options.tip_joints[i]" for a name not in the skeleton,
// "fingertip_options.tip_joints" when empty and no default chains are found,
// "fingertip_options.extrapolation_fraction" / ".metres_per_unit" when
// negative, zero (unit) or not finite.
Result<FingertipTrack> FingertipPositions(const BvhMotion& motion, const FingertipOptions& options);

// The tip joints of the thumb, index and middle fingers, in that order: for
// each finger the first joint in file order whose name contains "thumb",
// "index" or "mid" (case-insensitive; Leap Motion: rThumb3, rIndex3, rMid3;
// ManipNet: THUMB_IP_FE, INDEX_DIP_FE, MIDDLE_DIP_FE) and has no child joint.
// A finger with no such joint is left out.
std::vector<std::string> DefaultFingerTipJoints(const BvhMotion& motion);

}  // namespace graspd

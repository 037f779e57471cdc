#pragma once
// graspd.v1 stream messages → the plain values a DemonstrationSession takes.
// Errors are INVALID_ARGUMENT naming the field. Thread-safe (pure functions).

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/common/geometry.h"
#include "core/common/result.h"
#include "graspd/v1/demonstration_service.pb.h"
#include "server/demonstration/demonstration_setup.h"

namespace graspd::server {

struct ObjectPoseSet {
  std::vector<std::optional<Pose>> X_CP;  // in part order; nullopt = not listed
  std::optional<Pose> X_CG;
};

// "object_poses.part_poses[i].part_name" (unknown or listed twice),
// "object_poses.part_poses[i].pose.*", "object_poses.glove_pose.*".
Result<ObjectPoseSet> ConvertObjectPoses(const v1::ObjectPoses& poses,
                                         const std::vector<SessionPart>& parts);

std::vector<Eigen::Vector3d> ConvertFingertips(const v1::GloveSample& sample);

}  // namespace graspd::server

#pragma once
// graspd.v1.Pose ↔ graspd::Pose. Thread-safe (pure functions).

#include <string>

#include "core/common/geometry.h"
#include "core/common/result.h"
#include "graspd/v1/geometry.pb.h"

namespace graspd {

// An unset pose or an all-zero quaternion (proto3's defaults) is the identity
// rotation; a quaternion within 1e-3 of unit norm is normalized. INVALID_ARGUMENT
// naming "<field>.position" / "<field>.orientation" for non-finite values or a
// quaternion norm further from 1.
Result<Pose> FromProtoPose(const v1::Pose& pose, const std::string& field);

void ToProtoPose(const Pose& pose, v1::Pose& out);
void ToProtoVector(const Eigen::Vector3d& p, v1::Vector3& out);

}  // namespace graspd

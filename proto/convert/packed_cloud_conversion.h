#pragma once
// core PackedCloud → graspd.v1.PackedPointCloud, shared by the server (model
// points in answers) and the client (clouds in requests). Thread-safe, pure.

#include "core/io/packed_cloud.h"
#include "graspd/v1/sensor.pb.h"

namespace graspd {

// Overwrites every field of `out`.
void ToProto(const PackedCloud& packed, v1::PackedPointCloud& out);

}  // namespace graspd

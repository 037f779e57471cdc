#pragma once
// Internal to core/object_segmentation (SegmentObject dispatches here).
// Method (6), sphere: PCL's SACMODEL_SPHERE (sphere_distance_m, radius within
// [min_radius_m, max_radius_m]); the inliers and the model.
// Input: finite, downsampled points in F. Never fails: a model that does not
// fit leaves ObjectSegment::points empty with a reason. Thread-safe.

#include "core/object_segmentation/method_input.h"
#include "core/object_segmentation/object_segmenter.h"

namespace graspd::internal {

ObjectSegment SegmentSphere(const MethodInput& input, const SegmentationContext& context,
                            const SegmentationConfig& config);

}  // namespace graspd::internal

#pragma once
// Internal to core/object_segmentation (SegmentObject dispatches here).
// Method (3), horizontal planar: the inliers of the dominant plane whose normal
// lies within max_axis_tilt_deg of context.up_F (SACMODEL_PERPENDICULAR_PLANE
// about up); without up_F, the dominant plane of any orientation.
// Input: finite, downsampled points in F. Never fails: a model that does not
// fit leaves ObjectSegment::points empty with a reason. Thread-safe.

#include "core/object_segmentation/method_input.h"
#include "core/object_segmentation/object_segmenter.h"

namespace graspd::internal {

ObjectSegment SegmentHorizontalPlane(const MethodInput& input, const SegmentationContext& context,
                                     const SegmentationConfig& config);

}  // namespace graspd::internal

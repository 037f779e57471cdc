#pragma once
// Internal to core/object_segmentation (SegmentObject dispatches here).
// Method (1), planar: the inliers of the dominant plane, any orientation.
// Input: finite, downsampled points in F. Never fails: a model that does not
// fit leaves ObjectSegment::points empty with a reason. Thread-safe.

#include "core/object_segmentation/method_input.h"
#include "core/object_segmentation/object_segmenter.h"

namespace graspd::internal {

ObjectSegment SegmentPlanar(const MethodInput& input, const SegmentationContext& context,
                            const SegmentationConfig& config);

}  // namespace graspd::internal

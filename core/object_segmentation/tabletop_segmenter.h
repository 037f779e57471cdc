#pragma once
// Internal to core/object_segmentation (SegmentObject dispatches here).
// Method (4), tabletop: the points on the sensor's side of the support plane
// farther than support_clearance_m from it. The plane is context.support_plane_F
// when given, else the dominant horizontal plane of the labelled cloud (with
// up_F), else its dominant plane; ObjectSegment::plane reports the one used.
// Input: finite, downsampled points in F. Never fails: a model that does not
// fit leaves ObjectSegment::points empty with a reason. Thread-safe.

#include "core/object_segmentation/method_input.h"
#include "core/object_segmentation/object_segmenter.h"

namespace graspd::internal {

ObjectSegment SegmentTabletop(const MethodInput& input, const SegmentationContext& context,
                              const SegmentationConfig& config);

}  // namespace graspd::internal

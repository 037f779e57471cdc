#pragma once
// Internal to core/object_segmentation (SegmentObject dispatches here).
// Method (7), region growing: pcl::RegionGrowing on normal smoothness
// (region_smoothness_deg between neighbours, region_curvature, k =
// region_neighbours); the largest region of at least min_region_points.
// Input: finite, downsampled points in F. Never fails: a model that does not
// fit leaves ObjectSegment::points empty with a reason. Thread-safe.

#include "core/object_segmentation/method_input.h"
#include "core/object_segmentation/object_segmenter.h"

namespace graspd::internal {

ObjectSegment SegmentRegionGrowing(const MethodInput& input, const SegmentationContext& context,
                                   const SegmentationConfig& config);

}  // namespace graspd::internal

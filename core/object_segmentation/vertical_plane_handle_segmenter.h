#pragma once
// Internal to core/object_segmentation (SegmentObject dispatches here).
// Method (2), vertical planar with handle (a door, a fridge, a monitor): the
// dominant plane whose normal is within max_axis_tilt_deg of perpendicular to
// context.up_F (SACMODEL_PARALLEL_PLANE about up; the dominant plane without
// up_F); the handle is the largest Euclidean cluster (handle_cluster_tolerance_m,
// at least min_handle_points) of the non-inliers on the sensor's side of the
// plane at a distance in (handle_min_distance_m, handle_max_distance_m] whose
// projection onto the plane lands on (or one handle_cluster_tolerance_m cell
// next to) the plane's inliers, so a floor or shelf in front is no handle.
// ObjectSegment::points = plane inliers + handle; ::handle = the handle only
// (empty with a reason when there is none, which is not a failure).
// Input: finite, downsampled points in F. Never fails: a model that does not
// fit leaves ObjectSegment::points empty with a reason. Thread-safe.

#include "core/object_segmentation/method_input.h"
#include "core/object_segmentation/object_segmenter.h"

namespace graspd::internal {

ObjectSegment SegmentVerticalPlaneWithHandle(const MethodInput& input,
                                             const SegmentationContext& context,
                                             const SegmentationConfig& config);

}  // namespace graspd::internal

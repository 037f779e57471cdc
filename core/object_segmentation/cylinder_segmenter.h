#pragma once
// Internal to core/object_segmentation (SegmentObject dispatches here).
// Method (5), cylinder: PCL's SACMODEL_CYLINDER on points with normals (as
// SACSegmentationFromNormals: normal_distance_weight, cylinder_distance_m,
// radius within [min_radius_m, max_radius_m]); the inliers and the model, whose
// point_on_axis_F is the inliers' centroid projected onto the axis.
// Input: finite, downsampled points in F. Never fails: a model that does not
// fit leaves ObjectSegment::points empty with a reason. Thread-safe.

#include "core/object_segmentation/method_input.h"
#include "core/object_segmentation/object_segmenter.h"

namespace graspd::internal {

ObjectSegment SegmentCylinder(const MethodInput& input, const SegmentationContext& context,
                              const SegmentationConfig& config);

}  // namespace graspd::internal

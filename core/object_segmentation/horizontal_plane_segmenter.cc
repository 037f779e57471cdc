#include "core/object_segmentation/horizontal_plane_segmenter.h"

namespace graspd::internal {

ObjectSegment SegmentHorizontalPlane(const MethodInput& input, const SegmentationContext& context,
                                     const SegmentationConfig& config) {
  ObjectSegment out;
  const PlaneAxisConstraint constraint =
      context.up_F ? PlaneAxisConstraint::kNormalAlongAxis : PlaneAxisConstraint::kNone;
  std::optional<PlaneSegment> plane =
      FitObjectPlane(input, constraint, context.up_F.value_or(Eigen::Vector3d::UnitZ()), context,
                     config, &out.reason);
  if (!plane) return out;
  out.plane = plane->plane;
  out.points = SubsetCloud(input, plane->inliers);
  return out;
}

}  // namespace graspd::internal

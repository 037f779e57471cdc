#include "core/object_segmentation/planar_segmenter.h"

namespace graspd::internal {

ObjectSegment SegmentPlanar(const MethodInput& input, const SegmentationContext& context,
                            const SegmentationConfig& config) {
  ObjectSegment out;
  std::optional<PlaneSegment> plane = FitObjectPlane(
      input, PlaneAxisConstraint::kNone, Eigen::Vector3d::UnitZ(), context, config, &out.reason);
  if (!plane) return out;
  out.plane = plane->plane;
  out.points = SubsetCloud(input, plane->inliers);
  return out;
}

}  // namespace graspd::internal

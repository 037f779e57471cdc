#include "core/object_segmentation/tabletop_segmenter.h"

#include <limits>

namespace graspd::internal {

ObjectSegment SegmentTabletop(const MethodInput& input, const SegmentationContext& context,
                              const SegmentationConfig& config) {
  ObjectSegment out;
  Plane support;
  if (context.support_plane_F) {
    support = OrientTowards(*context.support_plane_F, context.sensor_origin_F);
  } else {
    const PlaneAxisConstraint constraint =
        context.up_F ? PlaneAxisConstraint::kNormalAlongAxis : PlaneAxisConstraint::kNone;
    std::optional<PlaneSegment> plane =
        FitObjectPlane(input, constraint, context.up_F.value_or(Eigen::Vector3d::UnitZ()), context,
                       config, &out.reason);
    if (!plane) {
      out.reason = "no support plane: " + out.reason;
      return out;
    }
    support = plane->plane;
  }
  out.plane = support;
  const std::vector<std::uint32_t> kept = PointsInBand(
      input.points, support, config.support_clearance_m, std::numeric_limits<double>::infinity());
  if (kept.empty()) out.reason = "no points between the sensor and the support plane";
  out.points = SubsetCloud(input, kept);
  return out;
}

}  // namespace graspd::internal

// SegmentObject: validation, the shared preparation (finite points, voxel
// grid, support-plane drop) and the dispatch to the method units.
#include "core/object_segmentation/object_segmenter.h"

#include <chrono>
#include <exception>
#include <limits>

#include "core/object_segmentation/cylinder_segmenter.h"
#include "core/object_segmentation/horizontal_plane_segmenter.h"
#include "core/object_segmentation/method_input.h"
#include "core/object_segmentation/planar_segmenter.h"
#include "core/object_segmentation/region_growing_segmenter.h"
#include "core/object_segmentation/sphere_segmenter.h"
#include "core/object_segmentation/tabletop_segmenter.h"
#include "core/object_segmentation/vertical_plane_handle_segmenter.h"
#include "core/segmentation/voxel_downsampler.h"

namespace graspd {
namespace {

using internal::MethodInput;

// Fills the caller's *out field by field: returning the struct by value (a copy of its optionals)
// trips GCC 12's false -Wmaybe-uninitialized on the optional payloads.
MaybeError NormalizeContext(const SegmentationContext& context, SegmentationContext* out) {
  if (!context.sensor_origin_F.allFinite()) {
    return InvalidArgument("segmentation_context.sensor_origin_F", "must be finite");
  }
  out->sensor_origin_F = context.sensor_origin_F;
  if (context.up_F) {
    const Eigen::Vector3d& up = *context.up_F;
    const double norm = up.norm();
    if (!up.allFinite() || norm < 1e-9) {
      return InvalidArgument("segmentation_context.up_F", "must be a finite, non-zero vector");
    }
    out->up_F = up / norm;
  }
  if (context.support_plane_F) {
    const Plane& plane = *context.support_plane_F;
    const double norm = plane.normal.norm();
    if (!plane.normal.allFinite() || !std::isfinite(plane.d) || norm < 1e-9) {
      return InvalidArgument("segmentation_context.support_plane_F",
                             "needs a finite, non-zero normal and a finite offset");
    }
    out->support_plane_F = Plane{plane.normal / norm, plane.d / norm};
  }
  return std::nullopt;
}

// Finite points (colours kept), voxel-downsampled when voxel_size_m > 0.
MethodInput Prepare(const PointCloud& cloud, double voxel_size_m) {
  SampledPoints finite;
  finite.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (IsFinite(cloud.points[i])) finite.push_back(cloud.points[i], static_cast<std::uint32_t>(i));
  }
  SampledPoints kept = voxel_size_m > 0.0
                           ? VoxelDownsample(finite, static_cast<float>(voxel_size_m)).points
                           : std::move(finite);
  MethodInput input;
  input.frame_id = cloud.frame_id;
  input.points = std::move(kept.points);
  if (cloud.has_colors()) {
    input.colors.reserve(kept.source_index.size());
    for (const std::uint32_t s : kept.source_index) input.colors.push_back(cloud.colors[s]);
  }
  return input;
}

// Methods 5–7 drop the table inside the box before fitting or growing.
void DropSupportPoints(const Plane& support, const SegmentationContext& context,
                       const SegmentationConfig& config, MethodInput* input) {
  const Plane oriented = internal::OrientTowards(support, context.sensor_origin_F);
  const std::vector<std::uint32_t> kept = internal::PointsInBand(
      input->points, oriented, config.support_clearance_m, std::numeric_limits<double>::infinity());
  PointCloud subset = internal::SubsetCloud(*input, kept);
  input->points = std::move(subset.points);
  input->colors = std::move(subset.colors);
}

bool DropsSupport(SegmentationMethod method) {
  return method == SegmentationMethod::kCylinder || method == SegmentationMethod::kSphere ||
         method == SegmentationMethod::kRegionGrowing;
}

ObjectSegment Dispatch(SegmentationMethod method, const MethodInput& input,
                       const SegmentationContext& context, const SegmentationConfig& config) {
  switch (method) {
    case SegmentationMethod::kPlanar:
      return internal::SegmentPlanar(input, context, config);
    case SegmentationMethod::kVerticalPlanarWithHandle:
      return internal::SegmentVerticalPlaneWithHandle(input, context, config);
    case SegmentationMethod::kHorizontalPlanar:
      return internal::SegmentHorizontalPlane(input, context, config);
    case SegmentationMethod::kTabletop:
      return internal::SegmentTabletop(input, context, config);
    case SegmentationMethod::kCylinder:
      return internal::SegmentCylinder(input, context, config);
    case SegmentationMethod::kSphere:
      return internal::SegmentSphere(input, context, config);
    case SegmentationMethod::kRegionGrowing:
      return internal::SegmentRegionGrowing(input, context, config);
    case SegmentationMethod::kNone:
      break;
  }
  GRASPD_CHECK_MSG(false, "kNone and unknown methods are handled by SegmentObject");
  return {};
}

// Method 8: the labelled cloud as it is, without its non-finite points.
ObjectSegment KeepFinite(const PointCloud& cloud) {
  ObjectSegment out;
  MethodInput all = Prepare(cloud, 0.0);
  out.segmented_points = all.points.size();
  out.points.frame_id = all.frame_id;
  out.points.points = std::move(all.points);
  out.points.colors = std::move(all.colors);
  out.points.width = static_cast<std::uint32_t>(out.points.points.size());
  if (out.points.empty()) out.reason = "no finite points";
  return out;
}

}  // namespace

Result<ObjectSegment> SegmentObject(const PointCloud& labelled_cloud, SegmentationMethod method,
                                    const SegmentationContext& context,
                                    const SegmentationConfig& config, const std::string& field) {
  const auto start = std::chrono::steady_clock::now();
  if (!labelled_cloud.IsConsistent()) {
    return InvalidArgument(field, "inconsistent cloud: " + std::to_string(labelled_cloud.size()) +
                                      " points for " + std::to_string(labelled_cloud.width) + "x" +
                                      std::to_string(labelled_cloud.height) +
                                      ", colours/normals of other sizes");
  }
  const std::string name = SegmentationMethodName(method);
  if (name == "unknown") {
    return InvalidArgument(field + ".method", "unknown segmentation method " +
                                                  std::to_string(static_cast<int>(method)));
  }
  if (MaybeError e = ValidateSegmentationConfig(config)) return *e;
  SegmentationContext normalized;
  if (MaybeError e = NormalizeContext(context, &normalized)) return *e;

  try {
    ObjectSegment segment;
    const std::size_t finite = labelled_cloud.CountFinite();
    if (method == SegmentationMethod::kNone) {
      segment = KeepFinite(labelled_cloud);
    } else {
      MethodInput input = Prepare(labelled_cloud, config.voxel_size_m);
      if (DropsSupport(method) && config.drop_support_points && normalized.support_plane_F) {
        DropSupportPoints(*normalized.support_plane_F, normalized, config, &input);
      }
      if (input.points.empty()) {
        segment.reason = finite == 0 ? "no finite points" : "no points off the support plane";
      } else {
        segment = Dispatch(method, input, normalized, config);
      }
      segment.segmented_points = input.points.size();
    }
    segment.method = method;
    segment.input_points = finite;
    segment.points.frame_id = labelled_cloud.frame_id;
    segment.handle.frame_id = labelled_cloud.frame_id;
    segment.ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return segment;
  } catch (const std::exception& e) {
    return Error{ErrorCode::kInternal, field,
                 std::string(name) + " segmentation failed: " + e.what()};
  }
}

}  // namespace graspd

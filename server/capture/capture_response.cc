#include "server/capture/capture_response.h"

#include "core/io/packed_cloud.h"
#include "proto/convert/packed_cloud_conversion.h"
#include "proto/convert/pose_conversion.h"
#include "server/conversion/plan_response_conversion.h"

namespace graspd::server {

void AddCaptureTiming(const std::string& stage, double ms,
                      v1::ReconstructCaptureResponse& response) {
  v1::StageTiming& t = *response.add_timings();
  t.set_stage(stage);
  t.set_ms(ms);
}

void FillCaptureResponse(const CaptureResult& result, const std::string& frame_id,
                         std::uint64_t max_cloud_bytes, v1::ReconstructCaptureResponse& response) {
  response.set_frame_id(frame_id);
  response.set_num_points(static_cast<std::uint32_t>(result.object_W.size()));
  response.set_num_sparse_points(static_cast<std::uint32_t>(result.sparse_points));
  response.set_num_outliers_removed(static_cast<std::uint32_t>(result.outliers_removed));
  response.set_frames_used(static_cast<std::uint32_t>(result.frames_used));
  for (const std::string& w : result.warnings) response.add_warnings(w);
  if (!result.object_W.empty()) {
    PointCloud object = result.object_W;
    object.frame_id = frame_id;
    PackedCloud packed = PackCloud(object);
    if (packed.data.size() <= max_cloud_bytes) {
      ToProto(packed, *response.mutable_object_cloud());
    } else {
      response.add_warnings("object_cloud: " + std::to_string(packed.data.size()) +
                            " bytes do not fit in the answer; left out");
    }
    ToProtoBox(result.object_box_W, frame_id, *response.mutable_object_box());
  }
  if (result.ground_inliers > 0) {
    v1::Plane& plane = *response.mutable_ground_plane();
    plane.set_frame_id(frame_id);
    ToProtoVector(result.ground_W.normal, *plane.mutable_normal());
    plane.set_d_m(result.ground_W.d);
    plane.set_inlier_count(static_cast<std::uint32_t>(result.ground_inliers));
  }
  for (const CaptureViewGrasps& view : result.views) {
    v1::CaptureViewGrasps& out = *response.add_views();
    out.set_view(view.view);
    ToProtoPose(view.X_WC, *out.mutable_camera_pose());
    out.set_candidates(static_cast<std::uint32_t>(view.candidates));
    out.set_rejected_below_plane(static_cast<std::uint32_t>(view.rejected_below_plane));
    for (const Grasp& g : view.grasps_W) ToProtoGrasp(g, frame_id, *out.add_grasps());
    out.set_reason(view.reason);
  }
  for (const Grasp& g : result.grasps_W) ToProtoGrasp(g, frame_id, *response.add_grasps());
  for (const StageTiming& t : result.timings) AddCaptureTiming(t.stage, t.ms, response);
  response.set_reason(result.reason);
}

}  // namespace graspd::server

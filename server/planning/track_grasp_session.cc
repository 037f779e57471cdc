#include "server/planning/track_grasp_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "core/common/stage_timing.h"
#include "proto/convert/pose_conversion.h"
#include "server/conversion/plan_request_conversion.h"
#include "server/conversion/plan_response_conversion.h"
#include "server/conversion/scene_decoding.h"
#include "server/limits/decode_admission.h"

namespace graspd::server {
namespace {

v1::TrackState ToProto(TrackState state) {
  switch (state) {
    case TrackState::kAcquiring:
      return v1::TRACK_STATE_ACQUIRING;
    case TrackState::kTracking:
      return v1::TRACK_STATE_TRACKING;
    case TrackState::kLost:
      return v1::TRACK_STATE_LOST;
  }
  return v1::TRACK_STATE_UNSPECIFIED;
}

void OverrideWindow(std::uint32_t requested, int& target) {
  if (requested > 0) target = static_cast<int>(std::min<std::uint32_t>(requested, 10'000));
}

}  // namespace

Result<TrackGraspSession> TrackGraspSession::Create(const v1::TrackGraspSetup& setup,
                                                    const ServerConfig& config,
                                                    std::shared_ptr<const PipelineModels> models) {
  TrackGraspSession s;
  s.models_ = std::move(models);
  GraspTrackingSetup tracking_setup;
  Result<TargetSpec> target = ConvertTargetSpec(setup.target(), *s.models_, "setup.target");
  if (!target.ok()) return target.error();
  tracking_setup.target = std::move(target).value();
  Result<Gripper> gripper = ConvertGripper(setup.gripper(), config.default_gripper);
  if (!gripper.ok()) {
    Error e = gripper.error();
    e.field = "setup." + e.field;
    return e;
  }
  tracking_setup.gripper = *gripper;
  GraspTrackerConfig& tracking = tracking_setup.tracking;
  tracking = config.tracking;
  const v1::TrackingOptions& o = setup.options();
  OverrideWindow(o.far_window(), tracking.far_window);
  OverrideWindow(o.near_window(), tracking.near_window);
  OverrideWindow(o.seen_window(), tracking.seen_window);
  OverrideWindow(o.min_seen(), tracking.min_seen);
  if (!std::isfinite(o.near_distance_m()) || o.near_distance_m() < 0) {
    return InvalidArgument("setup.options.near_distance_m", "must be >= 0 (0 = server default)");
  }
  if (o.near_distance_m() > 0) tracking.near_distance_m = o.near_distance_m();
  if (auto e = ValidateGraspTrackerConfig(tracking)) {
    e->field = "setup.options." + e->field;
    return *e;
  }
  if (setup.has_table_plane()) {
    const v1::Vector3& n = setup.table_plane().normal();
    const Eigen::Vector3d normal(n.x(), n.y(), n.z());
    if (!normal.allFinite() || normal.norm() < 1e-9 || !std::isfinite(setup.table_plane().d_m())) {
      return InvalidArgument("setup.table_plane", "normal must be finite and non-zero");
    }
    tracking_setup.table_W = Plane{normal.normalized(), setup.table_plane().d_m() / normal.norm()};
  }
  tracking_setup.crop_to_target = setup.crop_to_target();
  s.world_frame_id_ = setup.world_frame_id();
  s.limits_ = config.limits;
  s.pipeline_.emplace(std::move(tracking_setup), s.models_->depth_planner(),
                      s.models_->detector.get());
  return s;
}

Result<v1::TrackGraspResponse> TrackGraspSession::AddFrame(const v1::TrackFrame& frame) {
  const auto start = std::chrono::steady_clock::now();
  v1::TrackGraspResponse response;
  response.set_frame_index(frame_index_++);
  Result<Pose> X_WC = FromProtoPose(frame.camera_pose(), "frame.camera_pose");
  if (!X_WC.ok()) return X_WC.error();
  // One frame at a time per session (limits.max_sessions bound the sessions): the
  // pixel limit, no in-flight budget.
  ByteReservation unbudgeted;
  Result<RgbdImages> images = DecodeRgbdFrame(frame.rgbd(), "frame.rgbd",
                                              ServiceDecodeLimits(limits_, nullptr, unbudgeted));
  if (!images.ok()) return images.error();
  Result<TrackedFrameResult> tracked =
      pipeline_->AddFrame(*images, *X_WC, frame.time_s(), "setup.target");
  if (!tracked.ok()) return tracked.error();
  response.set_camera_to_table_m(tracked->camera_to_table_m);
  if (tracked->target_box) ToProtoImageBox(*tracked->target_box, *response.mutable_target_box());
  if (tracked->frame_grasp_W) {
    ToProtoGrasp(*tracked->frame_grasp_W, world_frame_id_, *response.mutable_frame_grasp());
  }
  response.set_reason(tracked->reason);
  const TrackUpdate* update = &tracked->update;
  response.set_state(ToProto(update->state));
  if (update->averaged_W) {
    ToProtoGrasp(*update->averaged_W, world_frame_id_, *response.mutable_averaged_grasp());
  }
  response.set_averaged_count(static_cast<std::uint32_t>(update->averaged_count));
  response.set_window(static_cast<std::uint32_t>(update->window));
  response.set_seen_in_window(static_cast<std::uint32_t>(update->seen_in_window));
  response.set_ms(MillisecondsSince(start));
  return response;
}

}  // namespace graspd::server

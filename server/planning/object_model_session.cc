#include "server/planning/object_model_session.h"

#include <chrono>

#include "core/common/stage_timing.h"
#include "proto/convert/pose_conversion.h"
#include "server/conversion/plan_request_conversion.h"
#include "server/conversion/plan_response_conversion.h"
#include "server/conversion/scene_decoding.h"
#include "server/limits/decode_admission.h"
#include "server/planning/pipeline_configs.h"

namespace graspd::server {
namespace {

v1::ViewStatus ToProto(ViewStatus status) {
  switch (status) {
    case ViewStatus::kInitialized:
      return v1::VIEW_STATUS_INITIALIZED;
    case ViewStatus::kAccepted:
      return v1::VIEW_STATUS_ACCEPTED;
    case ViewStatus::kRejected:
      return v1::VIEW_STATUS_REJECTED;
    case ViewStatus::kRestarted:
      return v1::VIEW_STATUS_RESTARTED;
  }
  return v1::VIEW_STATUS_UNSPECIFIED;
}

}  // namespace

Result<ObjectModelSession> ObjectModelSession::Create(
    const v1::BuildObjectModelSetup& setup, const ServerConfig& config,
    std::shared_ptr<const PipelineModels> models) {
  ObjectModelSession s;
  s.models_ = std::move(models);
  if (setup.has_target() && setup.target().kind_case() != v1::Target::KIND_NOT_SET) {
    Result<TargetSpec> target = ConvertTargetSpec(setup.target(), *s.models_, "setup.target");
    if (!target.ok()) return target.error();
    s.target_ = std::move(target).value();
  }
  if (!setup.segmentation_method().empty()) {
    s.method_override_ = ParseSegmentationMethod(setup.segmentation_method());
    if (!s.method_override_) {
      return InvalidArgument("setup.segmentation_method",
                             "unknown method '" + setup.segmentation_method() + "'");
    }
  }
  Result<Gripper> gripper = ConvertGripper(setup.gripper(), config.default_gripper);
  if (!gripper.ok()) {
    Error e = gripper.error();
    e.field = "setup." + e.field;
    return e;
  }
  ObjectModelConfig model = config.object_model;
  const v1::ObjectModelOptions& o = setup.options();
  for (auto [value, target, name] :
       {std::tuple{o.voxel_size_m(), &model.voxel_size_m, "voxel_size_m"},
        {o.max_rotation_deg(), &model.max_rotation_deg, "max_rotation_deg"},
        {o.max_translation_m(), &model.max_translation_m, "max_translation_m"},
        {o.max_fitness_m(), &model.max_fitness_m, "max_fitness_m"},
        {o.min_overlap(), &model.min_overlap, "min_overlap"},
        {o.max_correspondence_m(), &model.max_correspondence_m, "max_correspondence_m"}}) {
    if (auto e = OverrideUnlessZero(value, *target, std::string("setup.options.") + name))
      return *e;
  }
  if (auto e = ValidateObjectModelConfig(model)) {
    e->field = "setup.options." + e->field;
    return *e;
  }
  s.pipeline_.emplace(model, DetectionConfigFrom(config), *gripper,
                      setup.max_grasps() > 0 ? setup.max_grasps() : config.default_max_grasps);
  s.world_frame_id_ = setup.world_frame_id();
  s.limits_ = config.limits;
  return s;
}

Result<PointCloud> ObjectModelSession::ObjectFromRgbd(
    const v1::RgbdFrame& frame, v1::BuildObjectModelResponse& response) const {
  if (!target_.image_box && target_.class_name.empty()) {
    return InvalidArgument("setup.target", "RGB-D views need a target (class_name or image_box)");
  }
  // One view at a time per session (limits.max_sessions bound the sessions): the
  // pixel limit, no in-flight budget.
  ByteReservation unbudgeted;
  Result<RgbdImages> images =
      DecodeRgbdFrame(frame, "view.rgbd", ServiceDecodeLimits(limits_, nullptr, unbudgeted));
  if (!images.ok()) return images.error();
  Result<FoundTarget> found = FindTargetInFrame(target_, *images, *models_, "setup.target");
  if (!found.ok()) return found.error();
  if (!found->detection) return PointCloud{};
  ToProtoDetection(*found->detection, *response.mutable_detection());
  const SegmentationMethod method = method_override_ ? *method_override_
                                    : target_.class_name.empty()
                                        ? SegmentationMethod::kRegionGrowing
                                        : models_->segmentation_table.MethodFor(target_.class_name);
  Result<ObjectSegment> segment =
      pipeline_->SegmentTarget(*images, *found->detection, method, "view");
  if (!segment.ok()) return segment.error();
  response.set_segmentation(SegmentationMethodName(method));
  return std::move(segment->points);
}

Result<v1::BuildObjectModelResponse> ObjectModelSession::AddView(const v1::ObjectModelView& view) {
  const auto start = std::chrono::steady_clock::now();
  v1::BuildObjectModelResponse response;
  response.set_view_index(view_index_++);
  Result<Pose> X_WC = FromProtoPose(view.camera_pose(), "view.camera_pose");
  if (!X_WC.ok()) return X_WC.error();
  Result<PointCloud> object_C = Error{};
  switch (view.view_case()) {
    case v1::ObjectModelView::kRgbd:
      object_C = ObjectFromRgbd(view.rgbd(), response);
      break;
    case v1::ObjectModelView::kCloud:
      object_C = DecodePackedCloud(view.cloud(), "view.cloud");
      break;
    default:
      return InvalidArgument("view", "rgbd or cloud is required");
  }
  if (!object_C.ok()) return object_C.error();
  Result<ObjectModelViewResult> added = pipeline_->AddView(*object_C, *X_WC, "view");
  if (!added.ok()) return added.error();
  if (!added->update) {
    response.set_status(v1::VIEW_STATUS_NOT_SEEN);
  } else {
    const ModelUpdate& update = *added->update;
    response.set_status(ToProto(update.status));
    response.set_fitness_m(update.fitness_m);
    response.set_overlap(update.overlap);
    response.set_correction_rotation_deg(update.rotation_deg);
    response.set_correction_translation_m(update.translation_m);
  }
  response.set_reason(added->reason);
  response.set_views_in_model(static_cast<std::uint32_t>(added->views_in_model));
  if (added->box_W) ToProtoBox(*added->box_W, world_frame_id_, *response.mutable_collision_box());
  response.set_model_points(static_cast<std::uint32_t>(added->model_points));
  for (const Grasp& g : added->grasps_W) ToProtoGrasp(g, world_frame_id_, *response.add_grasps());
  response.set_ms(MillisecondsSince(start));
  return response;
}

}  // namespace graspd::server

#include <utility>

#include "core/pipelines/detection/detection_pipeline.h"
#include "core/pipelines/detection/object_in_frame.h"

namespace graspd {
namespace {

PointCloud Transformed(const PointCloud& cloud_C, const Pose& X_WC) {
  std::vector<Eigen::Vector3f> p_W;
  p_W.reserve(cloud_C.size());
  const Eigen::Isometry3f X = X_WC.cast<float>();
  for (const Eigen::Vector3f& p : cloud_C.points) {
    if (IsFinite(p)) p_W.push_back(X * p);
  }
  return PointCloud::Unorganized(std::move(p_W));
}

}  // namespace

ObjectModelPipeline::ObjectModelPipeline(ObjectModelConfig model, DetectionPlannerConfig detection,
                                         Gripper gripper, std::size_t max_grasps)
    : detection_(std::move(detection)),
      gripper_(std::move(gripper)),
      max_grasps_(max_grasps),
      builder_(std::move(model)) {}

Result<ObjectSegment> ObjectModelPipeline::SegmentTarget(const RgbdImages& images,
                                                         const Detection& target,
                                                         SegmentationMethod method,
                                                         const std::string& field) const {
  const PointCloud organized = BackProjectRgbd(images);
  const auto scene_support = [&] {
    return internal::ScenePlane(organized, detection_, std::nullopt);
  };
  Result<internal::ObjectInFrame> object = internal::CutObjectInFrame(
      organized, scene_support, target, 1, std::nullopt, detection_, field);
  if (!object.ok()) return object.error();
  return SegmentObject(object->labelled.cloud, method,
                       internal::ContextFor(object->support, std::nullopt), detection_.segmentation,
                       field);
}

Result<ObjectModelViewResult> ObjectModelPipeline::AddView(const PointCloud& object_C,
                                                           const Pose& X_WC,
                                                           const std::string& field) {
  ObjectModelViewResult out;
  if (object_C.CountFinite() < 10) {
    out.reason = object_C.empty() ? "the target was not found in this view"
                                  : "fewer than 10 points of the target in this view";
  } else {
    Result<ModelUpdate> update = builder_.AddView(Transformed(object_C, X_WC), field);
    if (!update.ok()) return update.error();
    out.seen = true;
    out.reason = update->reason;
    box_W_ = update->collision_box_W;
    views_in_model_ = update->views_in_model;
    out.update = std::move(update).value();
  }
  out.box_W = box_W_;
  out.views_in_model = views_in_model_;
  const PointCloud& model = builder_.model();
  out.model_points = model.size();
  if (!model.empty()) {
    AntipodalRequest request;
    request.object = &model;
    request.scene = &model;
    request.gripper = gripper_;
    request.sensor_origin_F = X_WC.translation();
    Result<AntipodalResult> grasps = SampleAntipodalGrasps(request, detection_.antipodal);
    if (!grasps.ok()) return grasps.error();
    out.grasps_W = std::move(grasps->grasps);
    if (out.grasps_W.size() > max_grasps_) out.grasps_W.resize(max_grasps_);
  }
  return out;
}

}  // namespace graspd

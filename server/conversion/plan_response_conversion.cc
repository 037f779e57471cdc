#include "server/conversion/plan_response_conversion.h"

#include <Eigen/Geometry>

#include "proto/convert/pose_conversion.h"

namespace graspd::server {
void ToProtoImageBox(const ImageBox& box, v1::ImageBox& out) {
  out.set_x_px(box.x);
  out.set_y_px(box.y);
  out.set_width_px(box.width);
  out.set_height_px(box.height);
}

void ToProtoBox(const OrientedBox& box, const std::string& frame_id, v1::OrientedBox& out) {
  out.set_frame_id(frame_id);
  ToProtoPose(box.X_FB, *out.mutable_pose());
  ToProtoVector(box.size_m, *out.mutable_size_m());
}

void ToProtoGrasp(const Grasp& grasp, const std::string& frame_id, v1::Grasp& out) {
  out.set_frame_id(frame_id);
  ToProtoPose(grasp.X_FG, *out.mutable_pose());
  out.set_opening_m(grasp.opening_m);
  out.set_force_n(grasp.force_n);
  out.set_score(grasp.score);
  out.set_approach(grasp.approach == ApproachKind::kTop ? v1::APPROACH_KIND_TOP
                                                        : v1::APPROACH_KIND_SIDE);
  out.set_object_id(grasp.object_id);
  out.set_planner(grasp.planner);
  // The approach is the grasp frame's +z.
  ToProtoVector(grasp.X_FG.linear().col(2), *out.mutable_approach_direction());
  if (grasp.image_grasp) {
    v1::ImageGrasp& g = *out.mutable_image_grasp();
    g.set_center_x_px(grasp.image_grasp->center_u_px);
    g.set_center_y_px(grasp.image_grasp->center_v_px);
    g.set_angle_rad(grasp.image_grasp->angle_rad);
    g.set_width_px(grasp.image_grasp->width_px);
    g.set_jaw_length_px(grasp.image_grasp->jaw_length_px);
  }
}

void ToProtoDetection(const Detection& detection, v1::Detection& out) {
  out.set_label(detection.label);
  out.set_confidence(detection.confidence);
  ToProtoImageBox(detection.box, *out.mutable_image_box());
}

namespace {

void ToProto(const DetectedObject& object, const std::string& frame_id, v1::DetectedObject& out) {
  out.set_id(object.id);
  out.set_label(object.label);
  out.set_confidence(object.confidence);
  if (object.image_box) ToProtoImageBox(*object.image_box, *out.mutable_image_box());
  ToProtoBox(object.collision_box, frame_id, *out.mutable_collision_box());
  ToProtoVector(object.centroid_F, *out.mutable_centroid());
  out.set_point_count(static_cast<std::uint32_t>(object.point_count));
  out.set_segmentation(object.segmentation);
  out.set_no_grasp_reason(object.no_grasp_reason);
}

}  // namespace

void AddStageTiming(const std::string& stage, double ms, v1::PlanGraspsResponse& response) {
  v1::StageTiming& t = *response.add_stage_timings();
  t.set_stage(stage);
  t.set_ms(ms);
}

void FillPlanResponse(const PlanResult& result, const std::string& frame_id, v1::Planner planner,
                      v1::PlanGraspsResponse& response) {
  response.set_frame_id(frame_id);
  response.set_planner(planner);
  response.set_input_points(static_cast<std::uint32_t>(result.input_points));
  response.set_reason(result.reason);
  for (const DetectedObject& object : result.objects) {
    ToProto(object, frame_id, *response.add_objects());
  }
  for (const Grasp& grasp : result.grasps) ToProtoGrasp(grasp, frame_id, *response.add_grasps());
  if (result.support_plane) {
    v1::Plane& plane = *response.mutable_support_plane();
    plane.set_frame_id(frame_id);
    ToProtoVector(result.support_plane->normal, *plane.mutable_normal());
    plane.set_d_m(result.support_plane->d);
    plane.set_inlier_count(static_cast<std::uint32_t>(result.support_inliers));
  }
  for (const StageTiming& t : result.timings) AddStageTiming(t.stage, t.ms, response);
}

void FillArmChoice(const ArmChoice& choice, const std::vector<ArmDescription>& arms,
                   v1::ArmChoice& out) {
  if (choice.arm_index) out.set_arm(arms[*choice.arm_index].name);
  if (choice.grasp_index) out.set_grasp_index(static_cast<std::uint32_t>(*choice.grasp_index));
  out.set_reason(choice.reason);
  for (const ArmAttempt& a : choice.attempts) {
    v1::ArmAttempt& o = *out.add_attempts();
    o.set_arm(a.arm);
    o.set_hand_distance_m(a.hand_distance_m);
    o.set_reachable(a.reachable);
    o.set_reason(a.reason);
  }
}

}  // namespace graspd::server

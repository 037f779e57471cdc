#include "server/plan_response_conversion.h"

#include <Eigen/Geometry>

namespace graspd::server {
namespace {

void ToProto(const Eigen::Vector3d& v, v1::Vector3& out) {
  out.set_x(v.x());
  out.set_y(v.y());
  out.set_z(v.z());
}

void ToProto(const ImageBox& box, v1::ImageBox& out) {
  out.set_x_px(box.x);
  out.set_y_px(box.y);
  out.set_width_px(box.width);
  out.set_height_px(box.height);
}

void ToProto(const DetectedObject& object, const std::string& frame_id, v1::DetectedObject& out) {
  out.set_id(object.id);
  out.set_label(object.label);
  out.set_confidence(object.confidence);
  if (object.image_box) ToProto(*object.image_box, *out.mutable_image_box());
  v1::OrientedBox& box = *out.mutable_collision_box();
  box.set_frame_id(frame_id);
  server::ToProto(object.collision_box.X_FB, *box.mutable_pose());
  ToProto(object.collision_box.size_m, *box.mutable_size_m());
  ToProto(object.centroid_F, *out.mutable_centroid());
  out.set_point_count(static_cast<std::uint32_t>(object.point_count));
  out.set_segmentation(object.segmentation);
  out.set_no_grasp_reason(object.no_grasp_reason);
}

void ToProto(const Grasp& grasp, const std::string& frame_id, v1::Grasp& out) {
  out.set_frame_id(frame_id);
  server::ToProto(grasp.X_FG, *out.mutable_pose());
  out.set_opening_m(grasp.opening_m);
  out.set_force_n(grasp.force_n);
  out.set_score(grasp.score);
  out.set_approach(grasp.approach == ApproachKind::kTop ? v1::APPROACH_KIND_TOP
                                                        : v1::APPROACH_KIND_SIDE);
  out.set_object_id(grasp.object_id);
  out.set_planner(grasp.planner);
  // The approach is the grasp frame's +z.
  ToProto(Eigen::Vector3d(grasp.X_FG.linear().col(2)), *out.mutable_approach_direction());
  if (grasp.image_grasp) {
    v1::ImageGrasp& g = *out.mutable_image_grasp();
    g.set_center_x_px(grasp.image_grasp->center_u_px);
    g.set_center_y_px(grasp.image_grasp->center_v_px);
    g.set_angle_rad(grasp.image_grasp->angle_rad);
    g.set_width_px(grasp.image_grasp->width_px);
    g.set_jaw_length_px(grasp.image_grasp->jaw_length_px);
  }
}

}  // namespace

void ToProto(const Pose& X_FB, v1::Pose& out) {
  ToProto(Eigen::Vector3d(X_FB.translation()), *out.mutable_position());
  const Eigen::Quaterniond q(X_FB.rotation());
  v1::Quaternion& o = *out.mutable_orientation();
  o.set_x(q.x());
  o.set_y(q.y());
  o.set_z(q.z());
  o.set_w(q.w());
}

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
  for (const Grasp& grasp : result.grasps) ToProto(grasp, frame_id, *response.add_grasps());
  if (result.support_plane) {
    v1::Plane& plane = *response.mutable_support_plane();
    plane.set_frame_id(frame_id);
    ToProto(result.support_plane->normal, *plane.mutable_normal());
    plane.set_d_m(result.support_plane->d);
    plane.set_inlier_count(static_cast<std::uint32_t>(result.support_inliers));
  }
  for (const StageTiming& t : result.timings) AddStageTiming(t.stage, t.ms, response);
}

}  // namespace graspd::server

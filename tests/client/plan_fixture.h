#pragma once
// A tiny hand-built scene and answer for rendering and JSON tests: an 80x60
// organized cloud from a pinhole (fx = fy = 70, cx = 39.5, cy = 29.5) seeing a
// wall at z = 1 m with a 0.2 m cube face raised to z = 0.9 m in the middle,
// and a response with that cube as object 1 and one grasp on it.

#include <Eigen/Geometry>

#include "core/cloud/point_cloud.h"
#include "graspd/v1/grasp_planning_service.pb.h"

namespace graspd::testing {

inline constexpr double kFx = 70.0, kCx = 39.5, kCy = 29.5;

inline PointCloud TinyOrganizedCloud() {
  PointCloud c;
  c.width = 80;
  c.height = 60;
  c.frame_id = "cam";
  for (int v = 0; v < 60; ++v) {
    for (int u = 0; u < 80; ++u) {
      const double a = (u - kCx) / kFx, b = (v - kCy) / kFx;
      const bool on_cube = std::abs(a * 0.9) < 0.1 && std::abs(b * 0.9) < 0.1;
      const double z = on_cube ? 0.9 : 1.0;
      c.points.emplace_back(static_cast<float>(a * z), static_cast<float>(b * z),
                            static_cast<float>(z));
      c.colors.push_back(on_cube ? Rgb{200, 200, 200} : Rgb{50, 50, 50});
    }
  }
  return c;
}

inline graspd::v1::PlanGraspsResponse TinyResponse() {
  graspd::v1::PlanGraspsResponse r;
  r.set_frame_id("cam");
  r.set_total_ms(1.5);
  r.set_input_points(4800);
  auto* plane = r.mutable_support_plane();
  plane->set_frame_id("cam");
  plane->mutable_normal()->set_z(-1.0);
  plane->set_d_m(1.0);
  plane->set_inlier_count(4000);
  auto* o = r.add_objects();
  o->set_id(1);
  o->set_label("object");
  o->set_confidence(1.0f);
  o->set_point_count(300);
  auto* box = o->mutable_collision_box();
  box->set_frame_id("cam");
  box->mutable_pose()->mutable_position()->set_z(0.95);
  box->mutable_pose()->mutable_orientation()->set_w(1.0);
  box->mutable_size_m()->set_x(0.2);
  box->mutable_size_m()->set_y(0.2);
  box->mutable_size_m()->set_z(0.12);  // 0.89 to 1.01: holds the face at 0.9 despite float rounding
  o->mutable_centroid()->set_z(0.95);
  auto* g = r.add_grasps();
  g->set_frame_id("cam");
  g->set_object_id(1);
  g->set_opening_m(0.22);
  g->set_score(0.9);
  g->set_approach(graspd::v1::APPROACH_KIND_TOP);
  g->mutable_pose()->mutable_position()->set_z(0.95);
  g->mutable_pose()->mutable_orientation()->set_w(1.0);  // approach +z into the cube
  auto* t = r.add_stage_timings();
  t->set_stage("plane");
  t->set_ms(0.7);
  return r;
}

}  // namespace graspd::testing

#include "sim/bench_tool/service_planner.h"

#include <chrono>
#include <cmath>
#include <cstring>

#include "core/io/packed_cloud.h"
#include "core/io/rgbd_image.h"
#include "proto/convert/packed_cloud_conversion.h"
#include "proto/convert/pose_conversion.h"

namespace graspd::sim {
namespace {

void SetBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, graspd::v1::AxisAlignedBox& box) {
  ToProtoVector(lo, *box.mutable_min_m());
  ToProtoVector(hi, *box.mutable_max_m());
}

// The frame as an organized cloud in W (NaN where the sensor returned nothing): core's
// back-projection in C, then moved by X_WC.
PointCloud WorldCloud(const PlannerInput& in) {
  const RenderedFrame& f = *in.frame;
  const auto width = static_cast<std::uint32_t>(f.width_px),
             height = static_cast<std::uint32_t>(f.height_px);
  RgbdImages images;
  images.intrinsics = {width,           height,          in.camera.fx_px,
                       in.camera.fy_px, in.camera.cx_px, in.camera.cy_px};
  images.depth.width_px = width;
  images.depth.height_px = height;
  images.depth.depth_m = f.depth_m;
  images.color = ColorImage{width, height, f.rgb};
  PointCloud cloud = BackProjectRgbd(images);
  cloud.frame_id = "world";
  const Eigen::Isometry3f X_WC = in.X_WC.cast<float>();
  for (Eigen::Vector3f& p : cloud.points) {
    if (IsFinite(p)) p = X_WC * p;
  }
  return cloud;
}

void SetRgbd(const PlannerInput& in, graspd::v1::RgbdFrame& rgbd) {
  const RenderedFrame& f = *in.frame;
  auto& depth = *rgbd.mutable_depth();
  depth.set_frame_id("camera");
  depth.set_width_px(static_cast<std::uint32_t>(f.width_px));
  depth.set_height_px(static_cast<std::uint32_t>(f.height_px));
  depth.set_encoding(graspd::v1::IMAGE_ENCODING_DEPTH_F32);
  std::string bytes(f.depth_m.size() * sizeof(float), '\0');
  std::memcpy(bytes.data(), f.depth_m.data(), bytes.size());  // little-endian, as the API says
  depth.set_data(std::move(bytes));
  auto& color = *rgbd.mutable_color();
  color.set_frame_id("camera");
  color.set_width_px(static_cast<std::uint32_t>(f.width_px));
  color.set_height_px(static_cast<std::uint32_t>(f.height_px));
  color.set_encoding(graspd::v1::IMAGE_ENCODING_RGB8);
  color.set_data(std::string(f.rgb.begin(), f.rgb.end()));
  auto& k = *rgbd.mutable_intrinsics();
  k.set_width_px(static_cast<std::uint32_t>(f.width_px));
  k.set_height_px(static_cast<std::uint32_t>(f.height_px));
  k.set_fx_px(in.camera.fx_px);
  k.set_fy_px(in.camera.fy_px);
  k.set_cx_px(in.camera.cx_px);
  k.set_cy_px(in.camera.cy_px);
}

}  // namespace

graspd::v1::PlanGraspsRequest BuildPlanRequest(const ServicePlannerConfig& config,
                                               const PlannerInput& in) {
  graspd::v1::PlanGraspsRequest request;
  request.set_planner(config.planner);
  const Gripper& g = config.gripper;
  auto& gripper = *request.mutable_gripper();
  gripper.set_name(g.name);
  gripper.set_max_opening_m(g.max_opening_m);
  gripper.set_min_opening_m(g.min_opening_m);
  gripper.set_finger_depth_m(g.finger_depth_m);
  gripper.set_finger_width_m(g.finger_width_m);
  gripper.set_finger_thickness_m(g.finger_thickness_m);
  gripper.set_opening_margin_m(g.opening_margin_m);
  gripper.set_max_force_n(g.max_force_n);
  if (config.input == BenchInput::kCloud) {
    ToProto(PackCloud(WorldCloud(in)), *request.mutable_cloud());
    SetBox(config.workspace_min_W, config.workspace_max_W, *request.mutable_workspace());
    ToProtoVector(Eigen::Vector3d(0, 0, -1), *request.mutable_gravity());
    ToProtoVector(in.X_WC.translation(), *request.mutable_sensor_origin());
  } else {
    SetRgbd(in, *request.mutable_rgbd());
    const Eigen::Isometry3d X_CW = in.X_WC.inverse();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p_W((corner & 1 ? config.workspace_max_W : config.workspace_min_W).x(),
                                (corner & 2 ? config.workspace_max_W : config.workspace_min_W).y(),
                                (corner & 4 ? config.workspace_max_W : config.workspace_min_W).z());
      const Eigen::Vector3d p_C = X_CW * p_W;
      lo = lo.cwiseMin(p_C);
      hi = hi.cwiseMax(p_C);
    }
    SetBox(lo, hi, *request.mutable_workspace());
    ToProtoVector(X_CW.linear() * Eigen::Vector3d(0, 0, -1), *request.mutable_gravity());
    ToProtoVector(Eigen::Vector3d::Zero(), *request.mutable_sensor_origin());
  }
  return request;
}

PlannerAnswer AnswerFromResponse(const ServicePlannerConfig& config, const PlannerInput& in,
                                 const graspd::v1::PlanGraspsResponse& response) {
  PlannerAnswer answer;
  answer.plan_ms = response.total_ms();
  if (response.grasps_size() == 0) {
    answer.reason = response.reason().empty() ? "no grasp returned" : response.reason();
    for (const auto& object : response.objects()) {
      if (!object.no_grasp_reason().empty()) {
        answer.reason +=
            "; object " + std::to_string(object.id()) + ": " + object.no_grasp_reason();
      }
    }
    return answer;
  }
  const graspd::v1::Grasp& top = response.grasps(0);
  auto X_FG = FromProtoPose(top.pose(), "grasps[0].pose");
  if (!X_FG) {
    answer.error = true;
    answer.reason = X_FG.error().ToString();
    return answer;
  }
  const Eigen::Isometry3d X_WF =
      config.input == BenchInput::kCloud ? Eigen::Isometry3d::Identity() : in.X_WC;
  answer.has_grasp = true;
  answer.X_WG = X_WF * X_FG.value();
  answer.opening_m = top.opening_m();
  answer.score = top.score();
  if (top.approach() == graspd::v1::APPROACH_KIND_SIDE) {
    answer.approach = ApproachKind::kSide;
  } else if (top.approach() == graspd::v1::APPROACH_KIND_TOP) {
    answer.approach = ApproachKind::kTop;
  } else {
    // Unspecified: top when the approach points down within 45 degrees.
    answer.approach = answer.X_WG.linear().col(2).z() < -std::sqrt(0.5) ? ApproachKind::kTop
                                                                        : ApproachKind::kSide;
  }
  return answer;
}

GraspPlannerFn MakeServicePlanner(client::GraspdClient& client, ServicePlannerConfig config) {
  return [&client, config](const PlannerInput& in) {
    const graspd::v1::PlanGraspsRequest request = BuildPlanRequest(config, in);
    graspd::v1::PlanGraspsResponse response;
    client::CallOptions call;
    call.deadline = std::chrono::milliseconds(config.deadline_ms);
    const auto start = std::chrono::steady_clock::now();
    const grpc::Status status = client.PlanGrasps(request, &response, call);
    const double wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!status.ok()) {
      PlannerAnswer failed;
      failed.error = true;
      failed.reason = client::FormatStatus(status);
      failed.plan_ms = wall_ms;
      return failed;
    }
    PlannerAnswer answer = AnswerFromResponse(config, in, response);
    answer.plan_ms = wall_ms;  // what the client waited, transfer included
    return answer;
  };
}

}  // namespace graspd::sim

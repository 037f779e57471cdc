#include "client/graspctl/plan_request.h"

#include "client/graspctl/rgbd_files.h"
#include "core/io/cloud_file.h"
#include "core/io/rgbd_image.h"
#include "core/scene/synthetic_tabletop_scene.h"
#include "proto/convert/packed_cloud_conversion.h"
#include "proto/convert/rgbd_conversion.h"

namespace graspd::graspctl {
namespace {

namespace v1 = graspd::v1;

void SetVector(v1::Vector3* out, double x, double y, double z) {
  out->set_x(x);
  out->set_y(y);
  out->set_z(z);
}

// The organized cloud of the frame, for --png / --ply.
Result<PointCloud> RgbdFrameToCloud(const v1::RgbdFrame& frame) {
  Result<RgbdImages> images = DecodeRgbdFrame(frame, "rgbd");
  if (!images.ok()) return images.error();
  return BackProjectRgbd(*images);
}

}  // namespace

void ApplyPlanOptions(const PlanArgs& args, v1::PlanGraspsRequest& request) {
  request.set_planner(args.planner == "auto"         ? v1::PLANNER_AUTO
                      : args.planner == "antipodal"  ? v1::PLANNER_ANTIPODAL
                      : args.planner == "generative" ? v1::PLANNER_GENERATIVE
                                                     : v1::PLANNER_BOX);
  if (!args.target.empty()) request.mutable_target()->set_class_name(args.target);
  if (args.roi) {
    const auto& r = *args.roi;
    SetVector(request.mutable_workspace()->mutable_min_m(), r[0], r[1], r[2]);
    SetVector(request.mutable_workspace()->mutable_max_m(), r[3], r[4], r[5]);
  }
  v1::Gripper* g = request.mutable_gripper();
  // Order documented in plan_options.h; absent members stay 0 = the server's default.
  using Setter = void (v1::Gripper::*)(double);
  const Setter setters[] = {
      &v1::Gripper::set_max_opening_m,    &v1::Gripper::set_finger_depth_m,
      &v1::Gripper::set_finger_width_m,   &v1::Gripper::set_finger_thickness_m,
      &v1::Gripper::set_opening_margin_m, &v1::Gripper::set_max_force_n};
  for (std::size_t i = 0; i < args.gripper.size() && i < std::size(setters); ++i) {
    (g->*setters[i])(args.gripper[i]);
  }
  if (args.gravity) {
    SetVector(request.mutable_gravity(), args.gravity->x(), args.gravity->y(), args.gravity->z());
  }
  if (args.max_grasps > 0) request.mutable_limits()->set_max_grasps(args.max_grasps);
}

Result<LoadedPlan> LoadPlan(const PlanArgs& args, bool decode_locally) {
  LoadedPlan out;
  const SceneSource& s = args.scene;
  if (s.example) {
    TabletopSceneConfig config;
    config.seed = s.example_seed;
    Result<SyntheticTabletopScene> scene = SyntheticTabletopScene::Create(config);
    if (!scene.ok()) return scene.error();
    out.cloud = scene->cloud();
    ToProto(PackCloud(*out.cloud), *out.request.mutable_cloud());
  } else if (!s.scene_name.empty()) {
    out.request.set_scene_name(s.scene_name);
  } else if (!s.depth_path.empty()) {
    Result<v1::RgbdFrame> frame =
        LoadRgbdFrame(s.depth_path, s.color_path, s.intrinsics_path, s.depth_scale_m);
    if (!frame.ok()) return frame.error();
    if (decode_locally) {
      Result<PointCloud> cloud = RgbdFrameToCloud(*frame);
      if (!cloud.ok()) return cloud.error();
      out.cloud = std::move(cloud).value();
    }
    *out.request.mutable_rgbd() = std::move(frame).value();
  } else {
    Result<CloudFileFormat> format = CloudFormatFromPath(s.cloud_path);
    if (!format.ok()) return format.error();
    Result<std::string> bytes = ReadFileToString(s.cloud_path);
    if (!bytes.ok()) return bytes.error();
    if (decode_locally || s.packed) {
      Result<PointCloud> cloud = ReadCloudFile(*bytes, *format, s.cloud_path);
      if (!cloud.ok()) return cloud.error();
      out.cloud = std::move(cloud).value();
    }
    if (s.packed) {
      ToProto(PackCloud(*out.cloud), *out.request.mutable_cloud());
    } else {
      v1::CloudFile* file = out.request.mutable_cloud_file();
      file->set_format(*format == CloudFileFormat::kPcd ? v1::CLOUD_FILE_FORMAT_PCD
                                                        : v1::CLOUD_FILE_FORMAT_PLY);
      file->set_data(std::move(bytes).value());
    }
  }
  ApplyPlanOptions(args, out.request);
  return out;
}

}  // namespace graspd::graspctl

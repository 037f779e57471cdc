// transforms.json (nerfstudio / instant-ngp), the reader dispatch and the
// pose conversion. The ARKit-style reader is capture_files_arkit.cc, frame
// decoding capture_files_load.cc.
#include "core/capture/files/capture_files.h"

#include <cmath>
#include <filesystem>

#include <Eigen/SVD>

#include "core/capture/files/capture_files_json.h"
#include "core/capture/sfm/sfm_rigid_check.h"

namespace graspd {
namespace {

using capture_json::Json;
namespace fs = std::filesystem;

std::string FrameField(std::size_t i) { return "frames[" + std::to_string(i) + "]"; }

// The intrinsics keys of `object` (the top level or one frame), falling back
// to `shared` for keys it lacks. fl_x may come from camera_angle_x as
// instant-ngp writes it; cx, cy default to the image centre.
Result<CaptureCameraModel> ReadIntrinsics(const Json& object, const Json* shared,
                                          const std::string& prefix) {
  auto number = [&](const char* key) -> Result<std::optional<double>> {
    if (object.contains(key) || shared == nullptr) {
      return capture_json::OptionalNumber(object, key, prefix);
    }
    return capture_json::OptionalNumber(*shared, key, "");
  };
  auto required = [&](const char* key) -> Result<double> {
    Result<std::optional<double>> value = number(key);
    if (!value.ok()) return value.error();
    if (!*value) {
      // Shared intrinsics belong at the top level: name the key there.
      const bool top_level = shared != nullptr && !object.contains(key);
      return InvalidArgument(top_level ? key : capture_json::Field(prefix, key), "is missing");
    }
    return **value;
  };
  Result<double> w = required("w");
  if (!w.ok()) return w.error();
  Result<double> h = required("h");
  if (!h.ok()) return h.error();
  if (!(*w >= 1 && *w <= 65536 && *w == std::floor(*w))) {
    return InvalidArgument(capture_json::Field(prefix, "w"), "must be a positive whole width");
  }
  if (!(*h >= 1 && *h <= 65536 && *h == std::floor(*h))) {
    return InvalidArgument(capture_json::Field(prefix, "h"), "must be a positive whole height");
  }
  CaptureCameraModel camera;
  camera.intrinsics.width_px = static_cast<std::uint32_t>(*w);
  camera.intrinsics.height_px = static_cast<std::uint32_t>(*h);
  Result<std::optional<double>> fl_x = number("fl_x");
  if (!fl_x.ok()) return fl_x.error();
  if (!*fl_x) {
    Result<std::optional<double>> angle = number("camera_angle_x");
    if (!angle.ok()) return angle.error();
    if (!*angle)
      return InvalidArgument(shared != nullptr ? "fl_x" : capture_json::Field(prefix, "fl_x"),
                             "is missing");
    *fl_x = 0.5 * *w / std::tan(0.5 * **angle);
  }
  Result<std::optional<double>> fl_y = number("fl_y");
  if (!fl_y.ok()) return fl_y.error();
  Result<std::optional<double>> cx = number("cx");
  if (!cx.ok()) return cx.error();
  Result<std::optional<double>> cy = number("cy");
  if (!cy.ok()) return cy.error();
  camera.intrinsics.fx_px = **fl_x;
  camera.intrinsics.fy_px = fl_y->value_or(**fl_x);
  camera.intrinsics.cx_px = cx->value_or(*w / 2);
  camera.intrinsics.cy_px = cy->value_or(*h / 2);
  if (!(camera.intrinsics.fx_px > 0) || !(camera.intrinsics.fy_px > 0)) {
    return InvalidArgument(capture_json::Field(prefix, "fl_x"), "focal lengths must be positive");
  }
  std::vector<double> distortion;
  for (const char* key : {"k1", "k2", "p1", "p2", "k3"}) {
    Result<std::optional<double>> value = number(key);
    if (!value.ok()) return value.error();
    distortion.push_back(value->value_or(0.0));
  }
  if (distortion[4] == 0.0) distortion.pop_back();
  bool any = false;
  for (double d : distortion) any = any || d != 0.0;
  if (any) camera.distortion = std::move(distortion);
  const bool own_model = object.contains("camera_model") || shared == nullptr;
  const std::string model_field =
      own_model ? capture_json::Field(prefix, "camera_model") : std::string("camera_model");
  Result<std::optional<std::string>> model = capture_json::OptionalString(
      own_model ? object : *shared, "camera_model", own_model ? prefix : "");
  if (!model.ok()) return model.error();
  if (*model && **model != "OPENCV" && **model != "PINHOLE" && **model != "SIMPLE_PINHOLE") {
    return InvalidArgument(model_field, "'" + **model + "' is not supported (OPENCV or PINHOLE)");
  }
  return camera;
}

bool SameCamera(const CaptureCameraModel& a, const CaptureCameraModel& b) {
  const PinholeIntrinsics &x = a.intrinsics, &y = b.intrinsics;
  return x.width_px == y.width_px && x.height_px == y.height_px && x.fx_px == y.fx_px &&
         x.fy_px == y.fy_px && x.cx_px == y.cx_px && x.cy_px == y.cy_px &&
         a.distortion == b.distortion;
}

bool HasIntrinsicsKey(const Json& frame) {
  for (const char* key : {"fl_x", "fl_y", "cx", "cy", "w", "h", "k1", "k2", "p1", "p2", "k3"}) {
    if (frame.contains(key)) return true;
  }
  return false;
}

}  // namespace

Result<Pose> CameraToWorldToPose(const std::array<double, 16>& camera_to_world,
                                 CapturePoseConvention convention, double meters_per_unit,
                                 const std::string& field) {
  if (!(meters_per_unit > 0) || !std::isfinite(meters_per_unit)) {
    return InvalidArgument("meters_per_unit", "must be positive and finite");
  }
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m(r, c) = camera_to_world[static_cast<std::size_t>(r * 4 + c)];
  }
  const std::string why = WhyNotRigid(m);
  if (!why.empty()) return InvalidArgument(field, "not a rigid transform: " + why);
  // The nearest rotation, so that small export rounding does not accumulate.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m.topLeftCorner<3, 3>(),
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
  // OpenGL cameras look down -z with y up; OpenCV's look down +z with y down.
  if (convention == CapturePoseConvention::kOpenGl) R = R * Eigen::Vector3d(1, -1, -1).asDiagonal();
  Pose X_WC = Pose::Identity();
  X_WC.linear() = R;
  X_WC.translation() = m.topRightCorner<3, 1>() * meters_per_unit;
  return X_WC;
}

Result<CaptureFileSet> ReadTransformsJson(const std::string& path) {
  Result<Json> parsed = capture_json::ParseFile(path);
  if (!parsed.ok()) return parsed.error();
  const Json& json = *parsed;
  const fs::path folder = fs::path(path).parent_path();
  const auto frames = json.find("frames");
  if (frames == json.end()) return InvalidArgument("frames", "is missing");
  if (!frames->is_array()) return InvalidArgument("frames", "must be an array");

  CaptureFileSet set;
  set.convention = CapturePoseConvention::kOpenGl;
  Result<std::optional<double>> depth_scale =
      capture_json::OptionalNumber(json, "depth_unit_scale_factor", "");
  if (!depth_scale.ok()) return depth_scale.error();
  bool have_camera = false;
  for (std::size_t i = 0; i < frames->size(); ++i) {
    const Json& frame = (*frames)[i];
    const std::string prefix = FrameField(i);
    if (!frame.is_object()) return InvalidArgument(prefix, "must be an object");
    Result<CaptureCameraModel> camera = ReadIntrinsics(frame, &json, prefix);
    if (!camera.ok()) return camera.error();
    if (!have_camera) {
      set.camera = *camera;
      have_camera = true;
    } else if (HasIntrinsicsKey(frame) && !SameCamera(set.camera, *camera)) {
      return InvalidArgument(prefix + ".fl_x",
                             "per-frame intrinsics differ from frame 0's; one camera per capture");
    }
    Result<std::string> file_path = capture_json::RequiredString(frame, "file_path", prefix);
    if (!file_path.ok()) return file_path.error();
    Result<std::array<double, 16>> matrix =
        capture_json::RequiredMatrix4(frame, "transform_matrix", prefix);
    if (!matrix.ok()) return matrix.error();
    Result<Pose> pose =
        CameraToWorldToPose(*matrix, set.convention, 1.0, prefix + ".transform_matrix");
    if (!pose.ok()) return pose.error();
    Result<std::optional<std::string>> depth_path =
        capture_json::OptionalString(frame, "depth_file_path", prefix);
    if (!depth_path.ok()) return depth_path.error();

    const std::optional<fs::path> image = capture_json::ResolveImage(folder, *file_path);
    if (!image) {
      set.skipped.push_back(*file_path + ": listed but missing");
      continue;
    }
    CaptureFrameFile file;
    file.name = image->filename().string();
    file.image_path = image->string();
    file.camera_to_world = *matrix;
    if (*depth_path) {
      file.depth_path = (folder / **depth_path).string();
      file.depth_scale_m = depth_scale->value_or(0.001);
    }
    set.frames.push_back(std::move(file));
  }
  if (!have_camera) {
    // No frame to read intrinsics from: the top level must still be complete.
    Result<CaptureCameraModel> camera = ReadIntrinsics(json, nullptr, "");
    if (!camera.ok()) return camera.error();
    set.camera = *camera;
  }
  return set;
}

Result<CaptureFileSet> ReadCaptureFiles(const std::string& path) {
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) {
    if (fs::is_regular_file(p / "transforms.json", ec)) {
      return ReadTransformsJson((p / "transforms.json").string());
    }
    if (fs::is_regular_file(p / "capture.json", ec)) {
      return ReadArkitCapture((p / "capture.json").string());
    }
    return Error{ErrorCode::kNotFound, "path",
                 path + " holds neither transforms.json nor capture.json"};
  }
  Result<Json> parsed = capture_json::ParseFile(p);
  if (!parsed.ok()) return parsed.error();
  const Json& json = *parsed;
  if (json.contains("format")) return ReadArkitCapture(path);
  if (json.contains("frames")) return ReadTransformsJson(path);
  return InvalidArgument(p.filename().string(),
                         "is neither a transforms.json (no \"frames\") nor an ARKit-style capture "
                         "(no \"format\")");
}

}  // namespace graspd

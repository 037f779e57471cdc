// The ARKit-style capture.json (docs/arkit_capture.md).
#include <charconv>
#include <cmath>
#include <filesystem>

#include "core/capture/files/capture_files.h"
#include "core/capture/files/capture_files_json.h"

namespace graspd {
namespace {

using capture_json::Json;
namespace fs = std::filesystem;

constexpr const char* kFormat = "graspd.arkit_capture";

Result<CaptureCameraModel> ReadCamera(const Json& json) {
  const auto it = json.find("camera");
  if (it == json.end()) return InvalidArgument("camera", "is missing");
  if (!it->is_object()) return InvalidArgument("camera", "must be an object");
  CaptureCameraModel camera;
  double values[6];
  const char* keys[6] = {"width", "height", "fx", "fy", "cx", "cy"};
  for (int k = 0; k < 6; ++k) {
    Result<double> value = capture_json::RequiredNumber(*it, keys[k], "camera");
    if (!value.ok()) return value.error();
    values[k] = *value;
  }
  for (int k = 0; k < 2; ++k) {
    if (!(values[k] >= 1 && values[k] <= 65536 && values[k] == std::floor(values[k]))) {
      return InvalidArgument(std::string("camera.") + keys[k], "must be a positive whole number");
    }
  }
  if (!(values[2] > 0) || !(values[3] > 0)) {
    return InvalidArgument("camera.fx", "focal lengths must be positive");
  }
  camera.intrinsics = PinholeIntrinsics{static_cast<std::uint32_t>(values[0]),
                                        static_cast<std::uint32_t>(values[1]),
                                        values[2],
                                        values[3],
                                        values[4],
                                        values[5]};
  if (const auto d = it->find("distortion"); d != it->end()) {
    if (!d->is_array() || !(d->size() == 0 || d->size() == 4 || d->size() == 5)) {
      return InvalidArgument("camera.distortion",
                             "must be [k1, k2, p1, p2] or [k1, k2, p1, p2, k3]");
    }
    for (const Json& value : *d) {
      if (!value.is_number() || !std::isfinite(value.get<double>())) {
        return InvalidArgument("camera.distortion", "must hold finite numbers");
      }
      camera.distortion.push_back(value.get<double>());
    }
  }
  return camera;
}

// ARKit identifiers are UInt64; JSON tools lose precision above 2^53, so a
// decimal string is accepted too.
Result<std::uint64_t> ReadId(const Json& value, const std::string& field) {
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  if (value.is_number_integer() && value.get<std::int64_t>() >= 0) {
    return static_cast<std::uint64_t>(value.get<std::int64_t>());
  }
  if (value.is_string()) {
    const std::string text = value.get<std::string>();
    std::uint64_t id = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
    if (ec == std::errc() && end == text.data() + text.size() && !text.empty()) return id;
  }
  return InvalidArgument(field, "must be an unsigned integer (or its decimal string)");
}

Result<std::vector<CaptureFeaturePoint>> ReadFeaturePoints(const Json& frame,
                                                           const std::string& prefix) {
  std::vector<CaptureFeaturePoint> points;
  const auto it = frame.find("feature_points");
  if (it == frame.end() || it->is_null()) return points;
  const std::string field = prefix + ".feature_points";
  if (!it->is_array()) return InvalidArgument(field, "must be an array");
  for (std::size_t k = 0; k < it->size(); ++k) {
    const Json& entry = (*it)[k];
    const std::string entry_field = field + "[" + std::to_string(k) + "]";
    if (!entry.is_object() || !entry.contains("id") || !entry.contains("p_W")) {
      return InvalidArgument(entry_field, "must be an object with \"id\" and \"p_W\"");
    }
    Result<std::uint64_t> id = ReadId(entry["id"], entry_field + ".id");
    if (!id.ok()) return id.error();
    const Json& p = entry["p_W"];
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
        !p[2].is_number()) {
      return InvalidArgument(entry_field + ".p_W", "must be 3 numbers");
    }
    CaptureFeaturePoint point;
    point.id = *id;
    point.p_W = Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    if (!point.p_W.allFinite()) return InvalidArgument(entry_field + ".p_W", "must be finite");
    points.push_back(point);
  }
  return points;
}

}  // namespace

Result<CaptureFileSet> ReadArkitCapture(const std::string& path) {
  Result<Json> parsed = capture_json::ParseFile(path);
  if (!parsed.ok()) return parsed.error();
  const Json& json = *parsed;
  Result<std::string> format = capture_json::RequiredString(json, "format", "");
  if (!format.ok()) return format.error();
  if (*format != kFormat) {
    return InvalidArgument("format", "'" + *format + "' is not " + std::string(kFormat));
  }
  Result<double> version = capture_json::RequiredNumber(json, "version", "");
  if (!version.ok()) return version.error();
  if (*version != 1) return InvalidArgument("version", "only version 1 is supported");
  CaptureFileSet set;
  set.convention = CapturePoseConvention::kOpenGl;  // ARKit camera: x right, y up, z back
  set.meters_per_unit = 1.0;                        // ARKit's world is in metres
  Result<CaptureCameraModel> camera = ReadCamera(json);
  if (!camera.ok()) return camera.error();
  set.camera = *camera;
  const auto frames = json.find("frames");
  if (frames == json.end()) return InvalidArgument("frames", "is missing");
  if (!frames->is_array()) return InvalidArgument("frames", "must be an array");
  const fs::path folder = fs::path(path).parent_path();
  for (std::size_t i = 0; i < frames->size(); ++i) {
    const Json& frame = (*frames)[i];
    const std::string prefix = "frames[" + std::to_string(i) + "]";
    if (!frame.is_object()) return InvalidArgument(prefix, "must be an object");
    Result<std::string> image = capture_json::RequiredString(frame, "image", prefix);
    if (!image.ok()) return image.error();
    Result<std::array<double, 16>> matrix =
        capture_json::RequiredMatrix4(frame, "camera_to_world", prefix);
    if (!matrix.ok()) return matrix.error();
    Result<Pose> pose =
        CameraToWorldToPose(*matrix, set.convention, 1.0, prefix + ".camera_to_world");
    if (!pose.ok()) return pose.error();
    CaptureFrameFile file;
    file.camera_to_world = *matrix;
    if (const auto depth = frame.find("depth"); depth != frame.end() && !depth->is_null()) {
      if (!depth->is_object()) return InvalidArgument(prefix + ".depth", "must be an object");
      Result<std::string> depth_file =
          capture_json::RequiredString(*depth, "file", prefix + ".depth");
      if (!depth_file.ok()) return depth_file.error();
      Result<std::optional<double>> scale =
          capture_json::OptionalNumber(*depth, "scale_m", prefix + ".depth");
      if (!scale.ok()) return scale.error();
      if (*scale && !(**scale > 0)) {
        return InvalidArgument(prefix + ".depth.scale_m", "must be positive");
      }
      file.depth_path = (folder / *depth_file).string();
      file.depth_scale_m = scale->value_or(0.001);
    }
    Result<std::vector<CaptureFeaturePoint>> features = ReadFeaturePoints(frame, prefix);
    if (!features.ok()) return features.error();
    file.features = std::move(*features);
    const std::optional<fs::path> resolved = capture_json::ResolveImage(folder, *image);
    if (!resolved) {
      set.skipped.push_back(*image + ": listed but missing");
      continue;
    }
    file.name = resolved->filename().string();
    file.image_path = resolved->string();
    set.frames.push_back(std::move(file));
  }
  return set;
}

}  // namespace graspd

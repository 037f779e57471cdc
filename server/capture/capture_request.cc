#include "server/capture/capture_request.h"

#include <cmath>
#include <utility>

#include "core/io/decode_limits.h"
#include "proto/convert/rgbd_conversion.h"
#include "server/conversion/plan_request_conversion.h"
#include "server/planning/pipeline_configs.h"

namespace graspd::server {
namespace {

// Far above any phone camera, far below what would let a header force a huge
// allocation per decoded frame.
constexpr std::uint64_t kMaxImagePixels = std::uint64_t{1} << 26;
constexpr std::uint32_t kMaxKnnK = 100;
constexpr std::uint32_t kMaxViewCount = 64;
constexpr std::uint32_t kMaxGraspsPerView = 64;

Error LimitExceeded(const std::string& field, std::uint64_t value, const char* key,
                    std::uint64_t limit, const char* unit) {
  return Error{ErrorCode::kResourceExhausted, field,
               std::to_string(value) + " " + unit + " exceed the capture." + key + " limit of " +
                   std::to_string(limit)};
}

MaybeError ConvertCamera(const v1::CaptureCamera& camera, CaptureCameraModel& out) {
  const std::string field = "header.camera.intrinsics";
  const v1::CameraIntrinsics& in = camera.intrinsics();
  if (in.width_px() == 0 || in.height_px() == 0) {
    return InvalidArgument(field + ".width_px", "width_px and height_px must be positive");
  }
  if (std::uint64_t{in.width_px()} * in.height_px() > kMaxImagePixels) {
    return InvalidArgument(field + ".width_px", std::to_string(in.width_px()) + "x" +
                                                    std::to_string(in.height_px()) +
                                                    " pixels is more than 2^26");
  }
  if (!std::isfinite(in.fx_px()) || !std::isfinite(in.fy_px()) || in.fx_px() <= 0 ||
      in.fy_px() <= 0) {
    return InvalidArgument(field + ".fx_px", "fx_px and fy_px must be positive and finite");
  }
  if (!std::isfinite(in.cx_px()) || !std::isfinite(in.cy_px())) {
    return InvalidArgument(field + ".cx_px", "cx_px and cy_px must be finite");
  }
  const int n = in.distortion_size();
  if (n != 0 && n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
    return InvalidArgument(field + ".distortion",
                           std::to_string(n) + " coefficients; OpenCV takes 0, 4, 5, 8, 12 or 14");
  }
  for (double k : in.distortion()) {
    if (!std::isfinite(k)) return InvalidArgument(field + ".distortion", "must be finite");
  }
  out.intrinsics = ToIntrinsics(in);
  out.distortion.assign(in.distortion().begin(), in.distortion().end());
  return std::nullopt;
}

MaybeError CountOption(std::uint32_t requested, std::uint32_t fallback, std::uint32_t max,
                       const std::string& field, int& out) {
  const std::uint32_t value = requested == 0 ? fallback : requested;
  if (value > max) {
    return InvalidArgument(field, std::to_string(value) + " is more than " + std::to_string(max));
  }
  out = static_cast<int>(value);
  return std::nullopt;
}

MaybeError ConvertOptions(const v1::CaptureOptions& in, const ServerConfig& config,
                          CaptureOptions& out) {
  out = CaptureOptionsFrom(config);  // the server's defaults, as for PLANNER_MULTI_VIEW
  CaptureCleaningOptions& cleaning = out.cleaning;
  if (auto e = OverrideUnlessZero(in.knn_epsilon_m(), cleaning.knn_epsilon_m,
                                  "header.options.knn_epsilon_m")) {
    return e;
  }
  if (auto e = OverrideUnlessZero(in.plane_distance_m(), cleaning.plane_distance_m,
                                  "header.options.plane_distance_m")) {
    return e;
  }
  if (auto e = CountOption(in.knn_k(), static_cast<std::uint32_t>(cleaning.knn_k), kMaxKnnK,
                           "header.options.knn_k", cleaning.knn_k)) {
    return e;
  }
  if (auto e = CountOption(in.view_count(), static_cast<std::uint32_t>(out.views.view_count),
                           kMaxViewCount, "header.options.view_count", out.views.view_count)) {
    return e;
  }
  return CountOption(in.max_grasps_per_view(),
                     static_cast<std::uint32_t>(out.views.max_grasps_per_view), kMaxGraspsPerView,
                     "header.options.max_grasps_per_view", out.views.max_grasps_per_view);
}

Result<std::optional<Eigen::Vector3d>> ConvertUp(const v1::ReconstructCaptureHeader& header) {
  if (!header.has_up()) return std::optional<Eigen::Vector3d>();
  const Eigen::Vector3d up(header.up().x(), header.up().y(), header.up().z());
  if (!up.allFinite()) return InvalidArgument("header.up", "must be finite");
  if (up.isZero()) return std::optional<Eigen::Vector3d>();  // proto3's unset
  return std::optional<Eigen::Vector3d>(up.normalized());
}

}  // namespace

std::string FrameField(std::size_t ordinal) { return "frames[" + std::to_string(ordinal) + "]"; }

Result<CaptureSettings> ConvertCaptureHeader(const v1::ReconstructCaptureHeader& header,
                                             const ServerConfig& config) {
  const CaptureConfig& limits = config.capture;
  CaptureSettings s;
  s.input.frame_id = header.frame_id().empty() ? "world" : header.frame_id();
  s.frame_count = header.frame_count();
  s.cloud_size_bytes = header.cloud_size_bytes();
  if (s.frame_count == 0 && s.cloud_size_bytes == 0) {
    return InvalidArgument("header.frame_count",
                           "set frame_count (images follow) or cloud_size_bytes (a PLY follows)");
  }
  if (s.frame_count > 0 && s.cloud_size_bytes > 0) {
    return InvalidArgument("header.cloud_size_bytes",
                           "a capture is frames or a cloud, not both (frame_count is set)");
  }
  if (s.frame_count > limits.max_frames) {
    return LimitExceeded("header.frame_count", s.frame_count, "max_frames", limits.max_frames,
                         "frames");
  }
  if (s.cloud_size_bytes > static_cast<std::uint64_t>(limits.max_cloud_bytes)) {
    return LimitExceeded("header.cloud_size_bytes", s.cloud_size_bytes, "max_cloud_bytes",
                         static_cast<std::uint64_t>(limits.max_cloud_bytes), "bytes");
  }
  s.meters_per_unit = header.meters_per_unit() == 0 ? 1.0 : header.meters_per_unit();
  if (!std::isfinite(s.meters_per_unit) || s.meters_per_unit <= 0) {
    return InvalidArgument("header.meters_per_unit", "must be positive, or 0 for 1");
  }
  if (!s.is_cloud()) {
    if (auto e = ConvertCamera(header.camera(), s.input.camera)) return *e;
    // Every frame decodes to this size: refuse an absurd one before any image arrives.
    DecodeLimits pixels;
    pixels.max_pixels = static_cast<std::uint64_t>(config.limits.max_decoded_pixels);
    pixels.max_pixels_name = "limits.max_decoded_pixels";
    const PinholeIntrinsics& k = s.input.camera.intrinsics;
    if (auto e = CheckDeclaredPixels(k.width_px, k.height_px, pixels, "header.camera.intrinsics")) {
      return *e;
    }
    switch (header.pose_convention()) {
      case v1::POSE_CONVENTION_OPENCV:
        s.convention = CapturePoseConvention::kOpenCv;
        break;
      case v1::POSE_CONVENTION_OPENGL:
        s.convention = CapturePoseConvention::kOpenGl;
        break;
      default:
        return InvalidArgument("header.pose_convention", "must be OPENCV or OPENGL");
    }
  }
  Result<std::optional<Eigen::Vector3d>> up = ConvertUp(header);
  if (!up.ok()) return up.error();
  s.input.up_W = *up;
  Result<Gripper> gripper = ConvertGripper(header.gripper(), config.default_gripper);
  if (!gripper.ok()) {
    Error e = gripper.error();
    e.field = "header." + e.field;
    return e;
  }
  s.input.gripper = *gripper;
  if (auto e = ConvertOptions(header.options(), config, s.options)) return *e;
  return s;
}

Result<PendingCaptureFrame> ConvertFrameHeader(v1::CaptureFrameHeader& frame,
                                               const CaptureSettings& settings, std::size_t ordinal,
                                               std::uint64_t held_bytes_so_far,
                                               const CaptureConfig& limits) {
  const std::string field = FrameField(ordinal);
  PendingCaptureFrame out;
  out.name = frame.name().empty() ? "frame " + std::to_string(frame.index()) : frame.name();
  if (frame.camera_to_world_size() != 16) {
    return InvalidArgument(
        field + ".camera_to_world",
        std::to_string(frame.camera_to_world_size()) + " values; a row-major 4x4 has 16");
  }
  std::array<double, 16> matrix{};
  for (int i = 0; i < 16; ++i) matrix[static_cast<std::size_t>(i)] = frame.camera_to_world(i);
  Result<Pose> X_WC = CameraToWorldToPose(matrix, settings.convention, settings.meters_per_unit,
                                          field + ".camera_to_world");
  if (!X_WC.ok()) return X_WC.error();
  out.X_WC = *X_WC;
  out.image_size_bytes = frame.image_size_bytes();
  if (out.image_size_bytes == 0) {
    return InvalidArgument(field + ".image_size_bytes", "must be positive (a JPEG or PNG follows)");
  }
  const auto max_image = static_cast<std::uint64_t>(limits.max_image_bytes);
  if (out.image_size_bytes > max_image) {
    return LimitExceeded(field + ".image_size_bytes", out.image_size_bytes, "max_image_bytes",
                         max_image, "bytes");
  }
  if (frame.has_depth()) {
    Result<ImageView> depth = ToImageView(frame.depth(), field + ".depth");
    if (!depth.ok()) return depth.error();
    if (depth->encoding == ImageEncoding::kRgb8 || depth->encoding == ImageEncoding::kJpeg) {
      return InvalidArgument(field + ".depth.encoding", "must be DEPTH_U16, DEPTH_F32 or PNG");
    }
    out.depth.emplace(std::move(*frame.mutable_depth()));
  }
  const auto max_total = static_cast<std::uint64_t>(limits.max_total_bytes);
  if (held_bytes_so_far + out.held_bytes() > max_total) {
    return LimitExceeded(field + ".image_size_bytes", held_bytes_so_far + out.held_bytes(),
                         "max_total_bytes", max_total, "bytes of images");
  }
  out.features.reserve(static_cast<std::size_t>(frame.features_size()));
  for (int i = 0; i < frame.features_size(); ++i) {
    const v1::CaptureFeaturePoint& f = frame.features(i);
    const Eigen::Vector3d p(f.position().x(), f.position().y(), f.position().z());
    if (!p.allFinite()) {
      return InvalidArgument(field + ".features[" + std::to_string(i) + "].position",
                             "must be finite");
    }
    out.features.push_back({f.id(), p * settings.meters_per_unit});
  }
  out.image_bytes.reserve(static_cast<std::size_t>(out.image_size_bytes));
  return out;
}

}  // namespace graspd::server

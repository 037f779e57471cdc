#include "client/graspctl/capture_inputs.h"

#include <cctype>
#include <filesystem>
#include <system_error>

#include "core/capture/files/capture_files.h"
#include "core/io/cloud_file.h"

namespace graspd::graspctl {
namespace {

namespace fs = std::filesystem;
namespace v1 = graspd::v1;

bool IsPly(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".ply";
}

void SetCamera(const CaptureCameraModel& camera, v1::CaptureCamera& out) {
  v1::CameraIntrinsics& in = *out.mutable_intrinsics();
  in.set_width_px(camera.intrinsics.width_px);
  in.set_height_px(camera.intrinsics.height_px);
  in.set_fx_px(camera.intrinsics.fx_px);
  in.set_fy_px(camera.intrinsics.fy_px);
  in.set_cx_px(camera.intrinsics.cx_px);
  in.set_cy_px(camera.intrinsics.cy_px);
  for (double k : camera.distortion) in.add_distortion(k);
}

// One frame: the matrix as written, the image bytes, a depth PNG, features.
Result<client::CaptureUploadFrame> LoadFrame(const CaptureFrameFile& file, std::size_t index,
                                             std::vector<std::string>& notes) {
  client::CaptureUploadFrame frame;
  v1::CaptureFrameHeader& header = frame.header;
  header.set_index(static_cast<std::uint32_t>(index));
  header.set_name(file.name);
  for (double v : file.camera_to_world) header.add_camera_to_world(v);
  Result<std::string> image = ReadFileToString(file.image_path);
  if (!image.ok()) return Error{ErrorCode::kNotFound, file.image_path, "cannot read the image"};
  frame.image_bytes = std::move(image).value();
  if (!file.depth_path.empty()) {
    if (fs::path(file.depth_path).extension() != ".png") {
      notes.push_back(file.depth_path + ": depth other than 16-bit PNG is not sent");
    } else {
      Result<std::string> depth = ReadFileToString(file.depth_path);
      if (!depth.ok()) {
        return Error{ErrorCode::kNotFound, file.depth_path, "cannot read the depth image"};
      }
      v1::Image& d = *header.mutable_depth();
      d.set_encoding(v1::IMAGE_ENCODING_PNG);
      d.set_depth_scale_m(file.depth_scale_m);
      d.set_data(std::move(depth).value());
    }
  }
  for (const CaptureFeaturePoint& f : file.features) {
    v1::CaptureFeaturePoint& out = *header.add_features();
    out.set_id(f.id);
    // The reader keeps capture units; the server scales by meters_per_unit.
    out.mutable_position()->set_x(f.p_W.x());
    out.mutable_position()->set_y(f.p_W.y());
    out.mutable_position()->set_z(f.p_W.z());
  }
  return frame;
}

}  // namespace

Result<CaptureUpload> LoadCaptureUpload(const std::string& path, double meters_per_unit,
                                        std::uint32_t max_frames) {
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    return Error{ErrorCode::kNotFound, path, "no such file or folder"};
  }
  CaptureUpload upload;
  upload.header.set_frame_id("world");
  upload.header.set_meters_per_unit(meters_per_unit > 0 ? meters_per_unit : 1.0);
  if (!fs::is_directory(path, ec) && IsPly(path)) {
    Result<std::string> bytes = ReadFileToString(path);
    if (!bytes.ok()) return bytes.error();
    upload.cloud_ply = std::move(bytes).value();
    upload.source = "PLY cloud";
    return upload;
  }
  Result<CaptureFileSet> files = ReadCaptureFiles(path);
  if (!files.ok()) return files.error();
  if (meters_per_unit <= 0) upload.header.set_meters_per_unit(files->meters_per_unit.value_or(1.0));
  SetCamera(files->camera, *upload.header.mutable_camera());
  upload.header.set_pose_convention(files->convention == CapturePoseConvention::kOpenCv
                                        ? v1::POSE_CONVENTION_OPENCV
                                        : v1::POSE_CONVENTION_OPENGL);
  upload.skipped = files->skipped;
  std::size_t count = files->frames.size();
  if (max_frames > 0 && max_frames < count) count = max_frames;
  if (count == 0) {
    return InvalidArgument(path, "no frame of the capture has its image on disk");
  }
  upload.frames.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    Result<client::CaptureUploadFrame> frame = LoadFrame(files->frames[i], i, upload.skipped);
    if (!frame.ok()) return frame.error();
    upload.frames.push_back(std::move(frame).value());
  }
  upload.source =
      std::to_string(count) + " of " + std::to_string(files->frames.size()) + " frames with images";
  return upload;
}

}  // namespace graspd::graspctl

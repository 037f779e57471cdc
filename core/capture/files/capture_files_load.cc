// Decoding a capture's frames (LoadCaptureFrames), in parallel.
#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/capture/files/capture_files.h"
#include "core/io/image_header.h"

namespace graspd {
namespace {

std::optional<std::string> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

cv::Mat Decode(const std::string& bytes, int flags) {
  const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
  try {
    return cv::imdecode(raw, flags);
  } catch (const cv::Exception&) {
    return {};
  }
}

MaybeError LoadImage(const CaptureFrameFile& file, const PinholeIntrinsics& in,
                     const std::string& field, ColorImage* image) {
  const std::optional<std::string> bytes = ReadBytes(file.image_path);
  if (!bytes) return Error{ErrorCode::kNotFound, field, "cannot read " + file.image_path};
  const std::string size_text = std::to_string(in.width_px) + "x" + std::to_string(in.height_px);
  io_internal::ImageSize sniffed;
  // The header's size first: a wrong or hostile size is refused before decoding.
  if (io_internal::SniffImageSize(*bytes, sniffed) &&
      (sniffed.width != in.width_px || sniffed.height != in.height_px)) {
    return InvalidArgument(field, file.name + " is " + std::to_string(sniffed.width) + "x" +
                                      std::to_string(sniffed.height) + ", the camera's " +
                                      size_text);
  }
  const cv::Mat bgr = Decode(*bytes, cv::IMREAD_COLOR);
  if (bgr.empty()) return InvalidArgument(field, file.name + " does not decode as an image");
  if (static_cast<std::uint32_t>(bgr.cols) != in.width_px ||
      static_cast<std::uint32_t>(bgr.rows) != in.height_px) {
    return InvalidArgument(field, file.name + " is " + std::to_string(bgr.cols) + "x" +
                                      std::to_string(bgr.rows) + ", the camera's " + size_text);
  }
  image->width_px = in.width_px;
  image->height_px = in.height_px;
  image->rgb.resize(std::size_t{in.width_px} * in.height_px * 3);
  cv::Mat rgb(bgr.rows, bgr.cols, CV_8UC3, image->rgb.data());
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return std::nullopt;
}

MaybeError LoadDepth(const CaptureFrameFile& file, const std::string& field, DepthImage* depth) {
  const std::optional<std::string> bytes = ReadBytes(file.depth_path);
  if (!bytes) return Error{ErrorCode::kNotFound, field, "cannot read " + file.depth_path};
  const cv::Mat raw = Decode(*bytes, cv::IMREAD_UNCHANGED);
  if (raw.empty()) return InvalidArgument(field, file.depth_path + " does not decode as an image");
  if (raw.channels() != 1 || (raw.depth() != CV_16U && raw.depth() != CV_32F)) {
    return InvalidArgument(field, "depth must be one channel of 16-bit integers or 32-bit floats");
  }
  if (!(file.depth_scale_m > 0)) return InvalidArgument(field, "depth scale must be positive");
  cv::Mat metres;
  raw.convertTo(metres, CV_32F, file.depth_scale_m);
  depth->width_px = static_cast<std::uint32_t>(metres.cols);
  depth->height_px = static_cast<std::uint32_t>(metres.rows);
  depth->depth_m.assign(metres.begin<float>(), metres.end<float>());
  return std::nullopt;
}

}  // namespace

Result<std::vector<CaptureFrame>> LoadCaptureFrames(const CaptureFileSet& files,
                                                    double meters_per_unit,
                                                    std::size_t max_frames) {
  const std::size_t n =
      max_frames == 0 ? files.frames.size() : std::min(max_frames, files.frames.size());
  std::vector<CaptureFrame> frames(n);
  std::vector<MaybeError> errors(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string prefix = "frames[" + std::to_string(i) + "]";
    Result<Pose> pose = CameraToWorldToPose(files.frames[i].camera_to_world, files.convention,
                                            meters_per_unit, prefix + ".camera_to_world");
    if (!pose.ok()) return pose.error();
    frames[i].name = files.frames[i].name;
    frames[i].X_WC = *pose;
    for (CaptureFeaturePoint point : files.frames[i].features) {
      point.p_W *= meters_per_unit;
      frames[i].features.push_back(point);
    }
  }
  cv::parallel_for_(cv::Range(0, static_cast<int>(n)), [&](const cv::Range& range) {
    for (int k = range.start; k < range.end; ++k) {
      const auto i = static_cast<std::size_t>(k);
      const std::string prefix = "frames[" + std::to_string(i) + "]";
      const CaptureFrameFile& file = files.frames[i];
      errors[i] = LoadImage(file, files.camera.intrinsics, prefix + ".image", &frames[i].image);
      if (errors[i] || file.depth_path.empty()) continue;
      DepthImage depth;
      errors[i] = LoadDepth(file, prefix + ".depth", &depth);
      if (!errors[i]) frames[i].depth = std::move(depth);
    }
  });
  for (MaybeError& error : errors) {
    if (error) return *error;
  }
  return frames;
}

}  // namespace graspd

#include "client/graspctl/demo_frames.h"

#include <filesystem>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "client/graspctl/demo_inputs.h"
#include "core/io/cloud_file.h"

namespace graspd::graspctl {

struct FrameSource::State {
  std::vector<FrameFile> files;  // folder
  cv::VideoCapture video;        // or video
  std::string video_path;
  double fps = 0;
  std::size_t next = 0;
};

Result<FrameSource> FrameSource::Open(const std::string& folder_or_video, double fps) {
  auto state = std::make_unique<State>();
  std::error_code ec;
  if (std::filesystem::is_directory(folder_or_video, ec)) {
    Result<std::vector<FrameFile>> files = ListFrames(folder_or_video, fps > 0 ? fps : 30.0);
    if (!files.ok()) return files.error();
    state->files = std::move(files).value();
    return FrameSource(std::move(state));
  }
  if (!std::filesystem::is_regular_file(folder_or_video, ec)) {
    return InvalidArgument(folder_or_video, "neither a folder of frames nor a video file");
  }
  if (!state->video.open(folder_or_video)) {
    return InvalidArgument(folder_or_video, "OpenCV cannot open this video");
  }
  state->video_path = folder_or_video;
  state->fps = fps;
  return FrameSource(std::move(state));
}

FrameSource::FrameSource(std::unique_ptr<State> state) : state_(std::move(state)) {}
FrameSource::FrameSource(FrameSource&&) noexcept = default;
FrameSource& FrameSource::operator=(FrameSource&&) noexcept = default;
FrameSource::~FrameSource() = default;

Result<std::optional<EncodedFrame>> FrameSource::Next() {
  State& s = *state_;
  const std::size_t k = s.next++;
  if (s.video_path.empty()) {
    if (k >= s.files.size()) return std::optional<EncodedFrame>();
    const FrameFile& file = s.files[k];
    Result<std::string> bytes = ReadFileToString(file.path);
    if (!bytes.ok()) return bytes.error();
    const std::string ext = std::filesystem::path(file.path).extension().string();
    return std::optional<EncodedFrame>(
        EncodedFrame{file.t_s, std::move(bytes).value(), ext == ".png" || ext == ".PNG"});
  }
  const double container_ms = s.video.get(cv::CAP_PROP_POS_MSEC);
  cv::Mat image;
  if (!s.video.read(image) || image.empty()) return std::optional<EncodedFrame>();
  EncodedFrame frame;
  frame.t_s = s.fps > 0 ? static_cast<double>(k) / s.fps : container_ms / 1000.0;
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", image, png)) {
    return InvalidArgument(s.video_path, "frame " + std::to_string(k) + " cannot be encoded");
  }
  frame.bytes.assign(png.begin(), png.end());
  return std::optional<EncodedFrame>(std::move(frame));
}

}  // namespace graspd::graspctl

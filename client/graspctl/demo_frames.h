#pragma once
// The marker frames of `graspctl demo`, one at a time: from a folder (PNG/JPEG
// files in name order, timed by timestamps.txt or k / fps, sent as they are)
// or from a video file (OpenCV videoio; timed by the container's frame times,
// or k / fps when fps > 0 is given; each frame re-encoded as lossless PNG).
// Errors: INVALID_ARGUMENT naming the path. Not thread-safe.

#include <memory>
#include <optional>
#include <string>

#include "core/common/result.h"

namespace graspd::graspctl {

struct EncodedFrame {
  double t_s = 0;
  std::string bytes;
  bool png = true;  // else JPEG
};

class FrameSource {
 public:
  // `fps` <= 0: folder 30 Hz, video its own rate.
  static Result<FrameSource> Open(const std::string& folder_or_video, double fps);
  FrameSource(FrameSource&&) noexcept;
  FrameSource& operator=(FrameSource&&) noexcept;
  ~FrameSource();

  // The next frame; nullopt after the last one.
  Result<std::optional<EncodedFrame>> Next();

 private:
  struct State;
  explicit FrameSource(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace graspd::graspctl

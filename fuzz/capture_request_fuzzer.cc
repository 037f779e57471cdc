// Bytes as a whole ReconstructCapture stream: a sequence of
// ReconstructCaptureRequest messages, each preceded by its length as a
// protobuf varint (what protobuf's delimited format writes), fed one by one to
// CaptureUpload as the reactor does, then — when the stream is complete —
// every frame decoded (DecodeCaptureFrames: JPEG / PNG colour, depth). Limits
// are small so that a case stays fast. Invariants: a refused message names
// its field and Clear() leaves nothing held; the upload never holds more than
// capture.max_total_bytes; decoded frames have the camera's size.
#include <cstdint>
#include <string_view>

#include "core/common/check.h"
#include "fuzz/delimited_messages.h"
#include "graspd/v1/capture_service.pb.h"
#include "server/capture/capture_frame_decoding.h"
#include "server/capture/capture_upload.h"
#include "server/config/server_config.h"

namespace {

graspd::server::ServerConfig SmallLimits() {
  graspd::server::ServerConfig config;
  config.capture.max_frames = 6;
  config.capture.max_image_bytes = 64 << 10;
  config.capture.max_total_bytes = 192 << 10;
  config.capture.max_cloud_bytes = 64 << 10;
  return config;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const graspd::server::ServerConfig config = SmallLimits();
  graspd::server::CaptureUpload upload(config);
  std::string_view in(reinterpret_cast<const char*>(data), size);
  std::string_view body;
  for (int count = 0; count < 64 && graspd::fuzz::NextDelimitedMessage(in, body); ++count) {
    graspd::v1::ReconstructCaptureRequest message;
    if (!message.ParseFromArray(body.data(), static_cast<int>(body.size()))) return 0;
    if (graspd::MaybeError e = upload.Consume(message)) {
      GRASPD_CHECK(!e->field.empty() || !e->message.empty());
      upload.Clear();
      GRASPD_CHECK(upload.held_bytes() == 0 && upload.frames().empty() &&
                   upload.cloud_bytes().empty());
      return 0;
    }
    GRASPD_CHECK(upload.held_bytes() <= static_cast<std::uint64_t>(config.capture.max_total_bytes));
  }
  if (upload.CheckComplete().has_value()) return 0;
  GRASPD_CHECK(upload.settings().has_value());
  const graspd::server::CaptureSettings& settings = *upload.settings();
  if (settings.is_cloud()) {
    GRASPD_CHECK(upload.cloud_bytes().size() == settings.cloud_size_bytes);
    return 0;  // the PLY reader has its own target (ply_fuzzer)
  }
  GRASPD_CHECK(upload.frames().size() == settings.frame_count);
  graspd::Result<std::vector<graspd::CaptureFrame>> frames =
      graspd::server::DecodeCaptureFrames(upload.frames(), settings.input.camera);
  if (!frames.ok()) {
    GRASPD_CHECK(!frames.error().field.empty());
    return 0;
  }
  for (const graspd::CaptureFrame& frame : *frames) {
    GRASPD_CHECK(frame.image.width_px == settings.input.camera.intrinsics.width_px &&
                 frame.image.height_px == settings.input.camera.intrinsics.height_px);
    GRASPD_CHECK(frame.image.rgb.size() ==
                 std::size_t{frame.image.width_px} * frame.image.height_px * 3);
  }
  return 0;
}

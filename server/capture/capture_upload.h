#pragma once
// The state of one ReconstructCapture stream, independent of gRPC: a header
// first, then per frame a frame header and chunks holding exactly its image
// bytes (or, for a cloud capture, chunks holding exactly the PLY). Consume
// rejects anything out of order or over a limit the moment it arrives;
// CheckComplete tells at the end of the stream whether everything declared
// arrived ("frames: 3 of 5 arrived"). What the header (a cloud's size) and each
// frame header declare is reserved from the budget shared by all captures
// (capture.max_total_bytes_all_captures) as it is announced, before any byte is
// held; a capture that does not fit is refused with RESOURCE_EXHAUSTED naming
// the key, and Clear gives the bytes back. Not thread-safe: one per stream.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "graspd/v1/capture_service.pb.h"
#include "server/capture/capture_request.h"
#include "server/config/server_config.h"
#include "server/limits/byte_budget.h"

namespace graspd::server {

class CaptureUpload {
 public:
  // `budget` null: no cap over all captures (fuzzing, hand-built tests).
  explicit CaptureUpload(const ServerConfig& config, ByteBudget* budget = nullptr)
      : config_(config), budget_(budget) {}

  // Takes the message's parts (it may be left empty).
  MaybeError Consume(v1::ReconstructCaptureRequest& message);
  // INVALID_ARGUMENT naming what is missing, when the stream ended early.
  MaybeError CheckComplete() const;

  const std::optional<CaptureSettings>& settings() const { return settings_; }
  std::vector<PendingCaptureFrame>& frames() { return frames_; }
  std::string& cloud_bytes() { return cloud_bytes_; }
  std::uint64_t held_bytes() const { return held_bytes_; }
  // Drops every byte held and gives its reservation back (the upload keeps
  // nothing once it failed or was decoded).
  void Clear();

 private:
  MaybeError ConsumeFrameHeader(v1::CaptureFrameHeader& frame);
  MaybeError ConsumeChunk(std::string& chunk);
  // INVALID_ARGUMENT when the last frame's image is still short.
  MaybeError CheckLastFrameComplete(const std::string& before) const;
  // Adds `bytes` to what this capture holds of the shared budget.
  MaybeError Hold(std::uint64_t bytes);

  const ServerConfig& config_;
  ByteBudget* budget_;
  ByteReservation held_;  // of budget_
  std::optional<CaptureSettings> settings_;
  std::vector<PendingCaptureFrame> frames_;
  std::string cloud_bytes_;
  std::uint64_t held_bytes_ = 0;  // declared bytes of the frames so far
};

}  // namespace graspd::server

#include "server/capture/capture_upload.h"

#include <utility>

namespace graspd::server {

MaybeError CaptureUpload::Consume(v1::ReconstructCaptureRequest& message) {
  switch (message.part_case()) {
    case v1::ReconstructCaptureRequest::kHeader: {
      if (settings_) return InvalidArgument("header", "sent twice");
      Result<CaptureSettings> settings = ConvertCaptureHeader(message.header(), config_);
      if (!settings.ok()) return settings.error();
      settings_.emplace(std::move(settings).value());
      if (MaybeError e = Hold(settings_->is_cloud() ? settings_->cloud_size_bytes : 0)) {
        settings_.reset();
        return e;
      }
      if (settings_->is_cloud()) {
        cloud_bytes_.reserve(static_cast<std::size_t>(settings_->cloud_size_bytes));
      } else {
        frames_.reserve(settings_->frame_count);
      }
      return std::nullopt;
    }
    case v1::ReconstructCaptureRequest::kFrame:
      if (!settings_) return InvalidArgument("header", "must be the first message");
      return ConsumeFrameHeader(*message.mutable_frame());
    case v1::ReconstructCaptureRequest::kChunk:
      if (!settings_) return InvalidArgument("header", "must be the first message");
      return ConsumeChunk(*message.mutable_chunk());
    case v1::ReconstructCaptureRequest::PART_NOT_SET:
      break;
  }
  return InvalidArgument("part", "one of header, frame, chunk is required");
}

MaybeError CaptureUpload::ConsumeFrameHeader(v1::CaptureFrameHeader& frame) {
  if (settings_->is_cloud()) {
    return InvalidArgument(FrameField(frames_.size()),
                           "a cloud capture (header.cloud_size_bytes) takes chunks, not frames");
  }
  if (frames_.size() >= settings_->frame_count) {
    return InvalidArgument(FrameField(frames_.size()), "more frames than header.frame_count = " +
                                                           std::to_string(settings_->frame_count));
  }
  if (auto e = CheckLastFrameComplete("before the next frame header")) return e;
  Result<PendingCaptureFrame> pending =
      ConvertFrameHeader(frame, *settings_, frames_.size(), held_bytes_, config_.capture);
  if (!pending.ok()) return pending.error();
  if (MaybeError e = Hold(pending->held_bytes())) return e;
  held_bytes_ += pending->held_bytes();
  frames_.push_back(std::move(pending).value());
  return std::nullopt;
}

MaybeError CaptureUpload::ConsumeChunk(std::string& chunk) {
  const auto max_chunk = static_cast<std::size_t>(config_.upload_chunk_max_bytes);
  if (chunk.size() > max_chunk) {
    return InvalidArgument("chunk", std::to_string(chunk.size()) + " bytes exceed the " +
                                        std::to_string(max_chunk) + "-byte chunk limit");
  }
  if (settings_->is_cloud()) {
    const std::uint64_t declared = settings_->cloud_size_bytes;
    if (cloud_bytes_.size() + chunk.size() > declared) {
      return InvalidArgument(
          "chunk", "received " + std::to_string(cloud_bytes_.size() + chunk.size()) +
                       " bytes, more than header.cloud_size_bytes = " + std::to_string(declared));
    }
    cloud_bytes_.append(chunk);
    return std::nullopt;
  }
  if (frames_.empty()) return InvalidArgument("chunk", "arrived before the first frame header");
  PendingCaptureFrame& frame = frames_.back();
  if (frame.image_bytes.size() + chunk.size() > frame.image_size_bytes) {
    return InvalidArgument(
        "chunk",
        "received " + std::to_string(frame.image_bytes.size() + chunk.size()) + " bytes for " +
            FrameField(frames_.size() - 1) +
            ", more than its image_size_bytes = " + std::to_string(frame.image_size_bytes));
  }
  frame.image_bytes.append(chunk);
  return std::nullopt;
}

MaybeError CaptureUpload::CheckLastFrameComplete(const std::string& before) const {
  if (frames_.empty() || frames_.back().complete()) return std::nullopt;
  const PendingCaptureFrame& last = frames_.back();
  return InvalidArgument(FrameField(frames_.size() - 1) + ".image",
                         std::to_string(last.image_bytes.size()) + " of " +
                             std::to_string(last.image_size_bytes) + " bytes arrived " + before);
}

MaybeError CaptureUpload::CheckComplete() const {
  if (!settings_) return InvalidArgument("header", "must be the first message");
  if (settings_->is_cloud()) {
    if (cloud_bytes_.size() == settings_->cloud_size_bytes) return std::nullopt;
    return InvalidArgument("cloud", std::to_string(cloud_bytes_.size()) + " of " +
                                        std::to_string(settings_->cloud_size_bytes) +
                                        " bytes arrived; nothing was kept");
  }
  if (auto e = CheckLastFrameComplete("before the stream ended; nothing was kept")) return e;
  if (frames_.size() < settings_->frame_count) {
    return InvalidArgument("frames", std::to_string(frames_.size()) + " of " +
                                         std::to_string(settings_->frame_count) +
                                         " arrived; nothing was kept");
  }
  return std::nullopt;
}

MaybeError CaptureUpload::Hold(std::uint64_t bytes) {
  if (budget_ == nullptr || bytes == 0) return std::nullopt;
  // Declared sizes are already bounded by the per-capture limits, far below 2^63.
  const auto n = static_cast<std::int64_t>(bytes);
  if (held_.bytes() > 0) return held_.Grow(n);
  Result<ByteReservation> r = budget_->Reserve(n);
  if (!r.ok()) return r.error();
  held_ = std::move(r).value();
  return std::nullopt;
}

void CaptureUpload::Clear() {
  frames_ = {};
  cloud_bytes_ = std::string();
  held_bytes_ = 0;
  held_.reset();
}

}  // namespace graspd::server

#include "core/pipelines/demonstration/demonstration_pipeline.h"

#include <cmath>
#include <string>

#include "core/markers/gray_image.h"

namespace graspd {
namespace {

double MsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

std::vector<std::string> FingerNames(const SessionSetup& setup) {
  return setup.glove ? setup.glove->finger_names : std::vector<std::string>{};
}

}  // namespace

Result<DemonstrationSession> DemonstrationSession::Create(SessionSetup setup,
                                                          DemonstrationLimits limits) {
  std::vector<DemonstrationPart> parts;
  for (const SessionPart& part : setup.parts) {
    parts.push_back(DemonstrationPart{part.name, part.p_PM, part.surface_area_m2});
  }
  Result<DemonstrationAnalyzer> analyzer =
      DemonstrationAnalyzer::Create(std::move(parts), FingerNames(setup), setup.config);
  if (!analyzer.ok()) {
    Error e = analyzer.error();
    e.field = "setup." + e.field;
    return e;
  }
  return DemonstrationSession(std::move(setup), limits, std::move(analyzer).value());
}

DemonstrationSession::DemonstrationSession(SessionSetup setup, DemonstrationLimits limits,
                                           DemonstrationAnalyzer analyzer)
    : setup_(std::move(setup)),
      limits_(limits),
      analyzer_(std::move(analyzer)),
      glove_(setup_.glove ? setup_.glove->finger_names.size() : 0),
      frames_seen_(setup_.parts.size(), 0),
      frames_missed_(setup_.parts.size(), 0) {}

MaybeError DemonstrationSession::Queue(PendingFrame frame, const char* field) {
  const std::string t_field = std::string(field) + ".timestamp_s";
  if (!std::isfinite(frame.t_s)) return InvalidArgument(t_field, "must be finite");
  if (last_frame_t_s_ && frame.t_s < *last_frame_t_s_) {
    return InvalidArgument(t_field, "out of time order: " + std::to_string(frame.t_s) +
                                        " s is before the previous frame's " +
                                        std::to_string(*last_frame_t_s_) + " s");
  }
  if (frames_received_ >= limits_.max_frames) {
    return Error{
        ErrorCode::kResourceExhausted, field,
        "the session limit of " + std::to_string(limits_.max_frames) + " frames is reached"};
  }
  if (pending_.size() >= limits_.max_pending_frames) {
    return Error{ErrorCode::kResourceExhausted, field,
                 std::to_string(pending_.size()) +
                     " frames are waiting for a glove sample at or after their time"};
  }
  last_frame_t_s_ = frame.t_s;
  ++frames_received_;
  pending_.push_back(std::move(frame));
  return std::nullopt;
}

Result<std::vector<ProcessedFrame>> DemonstrationSession::AddImage(double t_s,
                                                                   std::string_view png_or_jpeg) {
  if (setup_.source != PoseSourceKind::kMarkers) {
    return InvalidArgument("frame", "the session's pose_source is MOCAP: send object_poses");
  }
  if (static_cast<std::int64_t>(png_or_jpeg.size()) > limits_.max_frame_bytes) {
    return Error{ErrorCode::kResourceExhausted, "frame.image.data",
                 std::to_string(png_or_jpeg.size()) + " bytes exceed the " +
                     std::to_string(limits_.max_frame_bytes) + "-byte frame limit"};
  }
  const auto start = std::chrono::steady_clock::now();
  Result<GrayImage> image = DecodeGrayImage(png_or_jpeg, "frame.image.data");
  if (!image.ok()) return image.error();
  Result<std::vector<MarkerObservation>> markers = setup_.tracker->Detect(*image);
  if (!markers.ok()) {
    Error e = markers.error();
    e.field = "frame." + e.field;
    return e;
  }
  auto find = [&](int id) -> std::optional<Pose> {
    for (const MarkerObservation& m : *markers) {
      if (m.id == id) return m.X_CM;
    }
    return std::nullopt;
  };
  PendingFrame frame;
  frame.t_s = t_s;
  frame.detect_ms = MsSince(start);
  for (const SessionPart& part : setup_.parts) {
    std::optional<Pose> X_CM = find(part.marker_id);
    frame.X_CP.push_back(X_CM ? std::optional<Pose>(*X_CM * part.X_MP) : std::nullopt);
  }
  if (setup_.glove) {
    if (std::optional<Pose> X_CM = find(setup_.glove->marker_id))
      frame.X_CG = *X_CM * setup_.glove->X_MG;
  }
  if (MaybeError e = Queue(std::move(frame), "frame")) return *e;
  return Drain(false);
}

Result<std::vector<ProcessedFrame>> DemonstrationSession::AddPoses(
    double t_s, std::vector<std::optional<Pose>> X_CP, std::optional<Pose> X_CG) {
  if (setup_.source != PoseSourceKind::kMocap) {
    return InvalidArgument("object_poses", "the session's pose_source is MARKERS: send frames");
  }
  PendingFrame frame;
  frame.t_s = t_s;
  frame.X_CP = std::move(X_CP);
  frame.X_CG = X_CG ? *X_CG : Pose::Identity();
  if (MaybeError e = Queue(std::move(frame), "object_poses")) return *e;
  return Drain(false);
}

Result<std::vector<ProcessedFrame>> DemonstrationSession::AddGloveSample(
    double t_s, std::vector<Eigen::Vector3d> p_GF) {
  if (!setup_.glove) return InvalidArgument("glove_sample", "the set-up has no glove");
  // Samples are freed as frames use them; without frames they would pile up.
  if (glove_.size() >= limits_.max_pending_glove_samples) {
    return Error{ErrorCode::kResourceExhausted, "glove_sample",
                 std::to_string(glove_.size()) +
                     " glove samples are waiting for frames (demonstration."
                     "max_pending_glove_samples); send the frames they belong to"};
  }
  if (MaybeError e = glove_.Add(t_s, std::move(p_GF))) return *e;
  return Drain(false);
}

Result<std::vector<ProcessedFrame>> DemonstrationSession::Finish() { return Drain(true); }

Result<std::vector<ProcessedFrame>> DemonstrationSession::Drain(bool finishing) {
  std::vector<ProcessedFrame> done;
  while (!pending_.empty()) {
    PendingFrame& frame = pending_.front();
    const bool needs_glove = setup_.glove.has_value();
    if (needs_glove && !finishing && !glove_.Covers(frame.t_s)) break;
    std::optional<std::vector<Eigen::Vector3d>> p_CF;
    if (needs_glove && frame.X_CG) {
      if (std::optional<std::vector<Eigen::Vector3d>> p_GF = glove_.At(frame.t_s)) {
        p_CF.emplace();
        for (const Eigen::Vector3d& p : *p_GF) p_CF->push_back(*frame.X_CG * p);
      }
    }
    const auto start = std::chrono::steady_clock::now();
    graspd::Result<FrameReport> report = analyzer_.AddFrame(frame.t_s, frame.X_CP, p_CF);
    if (!report.ok()) {
      Error e = report.error();
      e.field = (setup_.source == PoseSourceKind::kMocap ? "object_poses" : "frame") +
                e.field.substr(e.field.find('.') == std::string::npos ? e.field.size()
                                                                      : e.field.find('.'));
      pending_.pop_front();
      return e;
    }
    ProcessedFrame out;
    out.t_s = frame.t_s;
    out.frames_processed = ++frames_processed_;
    out.glove_seen = p_CF.has_value();
    out.processing_ms = frame.detect_ms + MsSince(start);
    for (std::size_t i = 0; i < report->parts.size(); ++i) {
      ++(report->parts[i].seen ? frames_seen_ : frames_missed_)[i];
    }
    out.report = std::move(report).value();
    out.frames_seen = frames_seen_;
    out.frames_missed = frames_missed_;
    glove_.DropBefore(frame.t_s);
    pending_.pop_front();
    done.push_back(std::move(out));
  }
  return done;
}

}  // namespace graspd

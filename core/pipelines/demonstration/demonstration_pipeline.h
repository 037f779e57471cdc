#pragma once
// One demonstration in progress: joins part poses (from markers in camera
// images, or from motion capture), the glove marker and the glove's fingertip
// samples, and feeds the analyzer frame by frame.
//
// Per frame: X_CP = X_CM · X_MP for every part whose marker is seen; X_CG =
// X_CM(glove) · X_MG when the glove marker is seen (mocap: the given X_CG, or
// the identity); fingertips p_CF = X_CG · p_GF(t), the glove samples linearly
// interpolated to the frame time t. A frame waits until a glove sample at or
// after t has arrived (or Finish); frames outside the glove samples' time span
// carry no fingertips. Frames must come in non-decreasing time order.
// Errors are graspd::Error naming the proto field (INVALID_ARGUMENT,
// RESOURCE_EXHAUSTED for the limits); a rejected message changes nothing.
// Not thread-safe: one session is driven by one thread at a time.

#include <chrono>
#include <cstdint>
#include <deque>
#include <optional>
#include <string_view>
#include <vector>

#include "core/markers/aruco_marker_tracker.h"
#include "core/pipelines/demonstration/demonstration_analyzer.h"
#include "core/pipelines/demonstration/demonstration_limits.h"
#include "core/pipelines/demonstration/glove_track.h"

namespace graspd {

// The validated set-up of one demonstration (server/demonstration/
// demonstration_setup.h converts it from the API).
enum class PoseSourceKind { kMarkers, kMocap };

struct SessionPart {
  std::string name;
  int marker_id = 0;
  Pose X_MP = Pose::Identity();       // part P in its marker M
  std::vector<Eigen::Vector3f> p_PM;  // model points, part frame, m
  double surface_area_m2 = 0.0;
};

struct SessionGlove {
  int marker_id = 0;
  Pose X_MG = Pose::Identity();  // glove G in its marker M
  std::vector<std::string> finger_names;
};

struct SessionSetup {
  std::string frame_id = "camera";
  PoseSourceKind source = PoseSourceKind::kMarkers;
  std::optional<ArucoMarkerTracker> tracker;  // kMarkers only
  std::vector<SessionPart> parts;
  std::optional<SessionGlove> glove;
  DemonstrationConfig config;
};

struct ProcessedFrame {
  double t_s = 0;
  std::uint64_t frames_processed = 0;        // including this one
  bool glove_seen = false;                   // fingertips were known in this frame
  double processing_ms = 0;                  // decode + detect + map update
  FrameReport report;                        // per part: seen, points hit
  std::vector<std::uint32_t> frames_seen;    // per part, so far
  std::vector<std::uint32_t> frames_missed;  // per part, so far
};

class DemonstrationSession {
 public:
  static Result<DemonstrationSession> Create(SessionSetup setup, DemonstrationLimits limits);

  // Marker source: decode, detect, queue. `field` prefix "frame".
  Result<std::vector<ProcessedFrame>> AddImage(double t_s, std::string_view png_or_jpeg);
  // Mocap source: X_CP per part (nullopt = not captured), X_CG (nullopt = identity).
  Result<std::vector<ProcessedFrame>> AddPoses(double t_s, std::vector<std::optional<Pose>> X_CP,
                                               std::optional<Pose> X_CG);
  Result<std::vector<ProcessedFrame>> AddGloveSample(double t_s, std::vector<Eigen::Vector3d> p_GF);
  // Processes every frame still waiting.
  Result<std::vector<ProcessedFrame>> Finish();

  DemonstrationResult Analysis() const { return analyzer_.Result(); }
  const SessionSetup& setup() const { return setup_; }

 private:
  struct PendingFrame {
    double t_s = 0;
    std::vector<std::optional<Pose>> X_CP;
    std::optional<Pose> X_CG;  // nullopt: the glove was not seen
    double detect_ms = 0;      // decode + detection (marker source)
  };

  DemonstrationSession(SessionSetup setup, DemonstrationLimits limits,
                       DemonstrationAnalyzer analyzer);
  MaybeError Queue(PendingFrame frame, const char* field);
  Result<std::vector<ProcessedFrame>> Drain(bool finishing);

  SessionSetup setup_;
  DemonstrationLimits limits_;
  DemonstrationAnalyzer analyzer_;
  GloveTrack glove_;
  std::deque<PendingFrame> pending_;
  std::optional<double> last_frame_t_s_;
  std::uint64_t frames_received_ = 0;
  std::uint64_t frames_processed_ = 0;
  std::vector<std::uint32_t> frames_seen_;
  std::vector<std::uint32_t> frames_missed_;
};

}  // namespace graspd

#pragma once
// Closed-loop grasp averaging for pipeline C (docs/architecture.md, Pipeline C): per frame the
// planner's best grasp for the target (or none when the target was not seen)
// comes in, in the world frame W; the tracker averages the last N seen grasps
// (N = far_window while the camera is farther than near_distance_m from the
// table, near_window once within it) and declares LOST when the target was
// seen in fewer than min_seen of the last seen_window frames; it recovers to
// TRACKING as soon as min_seen of the last seen_window frames saw it again.
// Entering LOST forgets the earlier sightings (they say where the target was),
// so the average after a recovery holds new sightings only.
//
// The average: position and opening are arithmetic means, score the mean
// score; orientation is the quaternion average (Markley: the dominant
// eigenvector of sum q q^T, so quaternion signs do not matter) after each
// sighting is turned by pi about its approach axis z when its closing axis x
// opposes the latest sighting's (a parallel jaw's symmetry: the same grasp).
// The other fields (force, approach, object, planner) are the latest
// sighting's; image_grasp is cleared (it drew one frame, not the average).
// Not thread-safe: one tracker per stream.

#include <cstddef>
#include <memory>
#include <optional>

#include "core/common/result.h"
#include "core/grasp/grasp.h"

namespace graspd {

struct GraspTrackerConfig {
  int far_window = 10;
  int near_window = 20;
  double near_distance_m = 0.20;
  int seen_window = 10;
  int min_seen = 5;
};

enum class TrackState {
  kAcquiring,  // fewer than seen_window frames so far and not yet enough sightings
  kTracking,
  kLost,
};
const char* TrackStateName(TrackState state);  // "acquiring", "tracking", "lost"

struct TrackedFrame {
  std::optional<Grasp> best_grasp_W;  // empty: target not seen in this frame
  // Camera distance to the table (support plane), when known; NaN or
  // infinity = unknown (far). Near when < near_distance_m.
  double camera_to_table_m = 0.0;
  double time_s = 0.0;
};

struct TrackUpdate {
  TrackState state = TrackState::kAcquiring;
  std::optional<Grasp> averaged_W;  // empty while nothing was seen or when lost
  int averaged_count = 0;           // grasps in the average
  int window = 0;                   // N in force for this frame
  int seen_in_window = 0;           // sightings among the last seen_window frames
  std::size_t frames = 0;           // frames so far
};

class GraspTracker {
 public:
  explicit GraspTracker(GraspTrackerConfig config = {});
  ~GraspTracker();
  GraspTracker(GraspTracker&&) noexcept;
  GraspTracker& operator=(GraspTracker&&) noexcept;
  // INVALID_ARGUMENT naming "frame.time_s" for time going backwards or
  // non-finite, "frame.camera_to_table_m" for a negative distance,
  // "frame.best_grasp" for a pose that is not a finite rotation + translation
  // or a non-finite opening, or "config.<member>" for an invalid config. A
  // rejected frame changes nothing.
  Result<TrackUpdate> Add(const TrackedFrame& frame);
  void Reset();

 private:
  GraspTrackerConfig config_;
  struct State;  // the recent sightings, in the .cc
  std::unique_ptr<State> state_;
};

// INVALID_ARGUMENT naming the member for windows < 1, min_seen < 1,
// min_seen > seen_window or a negative / non-finite near_distance_m.
MaybeError ValidateGraspTrackerConfig(const GraspTrackerConfig& config);

}  // namespace graspd

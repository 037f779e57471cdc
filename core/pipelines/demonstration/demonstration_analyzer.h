#pragma once
// Per-frame accumulation of grasp and contact maps from a demonstration
// (docs/architecture.md, Pipeline E). Each part is a rigid point model p_PM in its own frame P
// (metres); a kd-tree over it is built once, at Create. Each frame gives the
// parts' poses X_CP in the camera frame C (nullopt = the part was not seen)
// and optionally the fingertips p_CF in C (one per finger, in finger_names
// order). Per frame and seen part:
//  - grasp: each fingertip is brought into P (p_PF = X_CP^-1 p_CF); the model
//    points within grasp_radius_m of it get +1 (or, with weight_by_distance,
//    1 - d / r_g, falling linearly from 1 at d = 0 to 0 at d = r_g); a point
//    near several fingertips in one frame is incremented once, by its largest
//    weight;
//  - contact: for each pair of parts seen in the same frame, the points of A
//    within contact_radius_m of some point of B get +1 in A's contact map, and
//    likewise for B (never weighted; once per frame however many parts touch).
// A part not seen in a frame gets nothing that frame (neither grasp nor contact).
// Errors are INVALID_ARGUMENT naming the field; a rejected frame changes
// nothing. Not thread-safe: one analyzer per demonstration, used by one thread
// at a time (Result() is const and may be called between frames).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/geometry.h"
#include "core/common/result.h"

namespace graspd {

struct DemonstrationPart {
  std::string name;
  std::vector<Eigen::Vector3f> p_PM;  // model points, part frame P, m; non-empty, finite
  // Surface area the points sample (m^2), for the per-finger area estimate
  // (area per point = surface_area_m2 / p_PM.size()); 0 = unknown, areas are 0.
  double surface_area_m2 = 0.0;
};

struct DemonstrationConfig {
  double grasp_radius_m = 0.01;     // r_g, > 0
  double contact_radius_m = 0.005;  // r_c, > 0
  bool weight_by_distance = false;  // grasp increment 1 - d / r_g instead of 1
};

struct PartFrameReport {
  bool seen = false;
  std::vector<std::uint32_t> grasp_points_per_finger;  // points within r_g this frame, per finger
  std::uint32_t grasp_points = 0;    // distinct points within r_g of any fingertip this frame
  std::uint32_t contact_points = 0;  // points within r_c of another seen part this frame
};

struct FrameReport {
  double t_s = 0.0;
  std::vector<PartFrameReport> parts;  // in part order
};

struct TimedPose {
  double t_s = 0.0;
  Pose X_CP = Pose::Identity();
};

struct FingertipSample {
  double t_s = 0.0;
  std::vector<Eigen::Vector3d> p_CF;  // one per finger, camera frame, m
};

struct FingerGraspSummary {
  std::string finger;
  std::uint32_t points_touched = 0;  // model points ever within r_g of this fingertip
  double area_m2 = 0.0;              // points_touched * surface_area_m2 / p_PM.size()
};

struct PartDemonstrationResult {
  std::string name;
  std::vector<float> grasp_count;               // v per model point (same order as p_PM)
  std::vector<float> contact_count;             // v per model point
  std::vector<std::uint8_t> grasp_equalized;    // EqualizeCounts(grasp_count)
  std::vector<std::uint8_t> contact_equalized;  // EqualizeCounts(contact_count)
  std::vector<TimedPose> trajectory;            // frames where the part was seen
  std::vector<FingerGraspSummary> fingers;      // in finger_names order
};

struct DemonstrationResult {
  std::vector<PartDemonstrationResult> parts;  // in part order
  std::vector<FingertipSample> fingertips;     // frames that carried glove data
  std::uint64_t frames = 0;                    // frames accepted
};

class DemonstrationAnalyzer {
 public:
  // INVALID_ARGUMENT: "parts" (empty), "parts[i].p_PM" (empty / non-finite),
  // "parts[i].name" (empty or duplicate), "finger_names[j]" (empty or
  // duplicate), "config.grasp_radius_m" / "config.contact_radius_m"
  // (non-positive or non-finite), "parts[i].surface_area_m2" (negative/NaN).
  static graspd::Result<DemonstrationAnalyzer> Create(std::vector<DemonstrationPart> parts,
                                                      std::vector<std::string> finger_names,
                                                      DemonstrationConfig config);

  DemonstrationAnalyzer(DemonstrationAnalyzer&&) noexcept;
  DemonstrationAnalyzer& operator=(DemonstrationAnalyzer&&) noexcept;
  ~DemonstrationAnalyzer();

  // X_CP: one entry per part. p_CF: nullopt = no glove data this frame.
  // INVALID_ARGUMENT: "frames.t_s" (non-finite, or "1.2 before previous 1.5"),
  // "frames.X_CP" (wrong count), "frames.X_CP[i]" (non-finite or not a rigid
  // transform), "frames.p_CF" (wrong number of fingertips), "frames.p_CF[j]"
  // (non-finite).
  graspd::Result<FrameReport> AddFrame(double t_s, const std::vector<std::optional<Pose>>& X_CP,
                                       const std::optional<std::vector<Eigen::Vector3d>>& p_CF);

  // Everything accumulated so far (equalization computed here).
  DemonstrationResult Result() const;

  const std::vector<std::string>& finger_names() const;
  std::size_t num_parts() const;

 private:
  struct State;
  explicit DemonstrationAnalyzer(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace graspd

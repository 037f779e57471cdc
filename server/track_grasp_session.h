#pragma once
// One TrackGrasp session (pipeline C in closed loop): per frame the target is
// found (detector class or fixed box), the depth planner (network or
// analytic) plans on the whole image with its output masked to the target's
// box, the best grasp is brought into the world frame by the camera pose and
// fed to a GraspTracker, whose average and state are the answer. The camera's
// distance to the table (the set-up's plane, else the median depth of the
// frame) picks the averaging window. Not thread-safe: its stream's strand only.

#include <cstdint>
#include <optional>
#include <string>

#include "core/common/result.h"
#include "core/grasp/gripper.h"
#include "core/tracking/grasp_tracker.h"
#include "graspd/v1/grasp_planning_service.pb.h"
#include "server/server_config.h"
#include "server/target_finder.h"

namespace graspd::server {

class TrackGraspSession {
 public:
  // INVALID_ARGUMENT naming "setup.<field>"; FAILED_PRECONDITION for a class
  // target without a detector.
  static Result<TrackGraspSession> Create(const v1::TrackGraspSetup& setup,
                                          const ServerConfig& config,
                                          std::shared_ptr<const PipelineModels> models);

  // INVALID_ARGUMENT naming "frame.<field>" for a bad pose, time or image.
  Result<v1::TrackGraspResponse> AddFrame(const v1::TrackFrame& frame);

  std::uint32_t frames() const { return frame_index_; }

 private:
  TrackGraspSession() = default;

  std::shared_ptr<const PipelineModels> models_;
  TargetSpec target_;
  Gripper gripper_;
  std::optional<Plane> table_W_;
  std::string world_frame_id_;
  bool crop_to_target_ = false;
  std::optional<GraspTracker> tracker_;
  std::uint32_t frame_index_ = 0;
};

}  // namespace graspd::server

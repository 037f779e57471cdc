#pragma once
// One TrackGrasp session: converts the set-up and each frame from the API and
// runs core's GraspTrackingPipeline (core/pipelines/generative/
// generative_pipeline.h, pipeline C in closed loop). Not thread-safe: its
// stream's strand only.

#include <cstdint>
#include <optional>
#include <string>

#include "core/common/result.h"
#include "core/pipelines/generative/generative_pipeline.h"
#include "graspd/v1/grasp_planning_service.pb.h"
#include "server/config/server_config.h"
#include "server/planning/target_finder.h"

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

  std::shared_ptr<const PipelineModels> models_;  // outlives pipeline_'s references
  std::string world_frame_id_;
  std::optional<GraspTrackingPipeline> pipeline_;
  ServiceLimits limits_;  // limits.max_decoded_pixels for each frame's images
  std::uint32_t frame_index_ = 0;
};

}  // namespace graspd::server

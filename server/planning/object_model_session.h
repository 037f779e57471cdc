#pragma once
// One BuildObjectModel session: converts the set-up and each view from the
// API, finds the target in RGB-D views, and runs core's ObjectModelPipeline
// (core/pipelines/detection/detection_pipeline.h, pipeline B over time). Not
// thread-safe: used by its stream's strand only.

#include <cstdint>
#include <optional>
#include <string>

#include "core/common/result.h"
#include "core/object_segmentation/object_segmenter.h"
#include "core/pipelines/detection/detection_pipeline.h"
#include "graspd/v1/grasp_planning_service.pb.h"
#include "server/calls/service_context.h"
#include "server/config/server_config.h"
#include "server/planning/target_finder.h"

namespace graspd::server {

class ObjectModelSession {
 public:
  // INVALID_ARGUMENT naming "setup.<field>" for a bad target, gripper,
  // options or method; FAILED_PRECONDITION for a class target without a detector.
  static Result<ObjectModelSession> Create(const v1::BuildObjectModelSetup& setup,
                                           const ServerConfig& config,
                                           std::shared_ptr<const PipelineModels> models);

  // INVALID_ARGUMENT naming "view.<field>" for a bad pose or undecodable view.
  Result<v1::BuildObjectModelResponse> AddView(const v1::ObjectModelView& view);

  std::uint32_t views() const { return view_index_; }

 private:
  ObjectModelSession() = default;
  // The object's points in the camera frame, or a response saying it was not seen.
  Result<PointCloud> ObjectFromRgbd(const v1::RgbdFrame& frame,
                                    v1::BuildObjectModelResponse& response) const;

  std::shared_ptr<const PipelineModels> models_;
  TargetSpec target_;
  std::optional<SegmentationMethod> method_override_;
  std::string world_frame_id_;
  std::optional<ObjectModelPipeline> pipeline_;
  ServiceLimits limits_;  // limits.max_decoded_pixels for each view's images
  std::uint32_t view_index_ = 0;
};

}  // namespace graspd::server

#pragma once
// One BuildObjectModel session (pipeline B over time): the set-up names the
// object and the thresholds; each view — an RGB-D frame (the target is
// detected, cut out and segmented with its class's method) or the object's
// cloud — is brought into the world frame by its camera pose and registered
// into the model; each answer carries the model's status, its PCA collision
// box and antipodal grasps on it, in the world frame. Not thread-safe: used by
// its stream's strand only.

#include <cstdint>
#include <optional>
#include <string>

#include "core/antipodal/antipodal_grasp_sampler.h"
#include "core/common/result.h"
#include "core/grasp/gripper.h"
#include "core/object_segmentation/object_segmenter.h"
#include "core/registration/object_model_builder.h"
#include "graspd/v1/grasp_planning_service.pb.h"
#include "server/server_config.h"
#include "server/service_context.h"
#include "server/target_finder.h"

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
  Gripper gripper_;
  SegmentationConfig segmentation_;
  AntipodalSamplerConfig antipodal_;
  std::size_t max_grasps_ = 16;
  std::string world_frame_id_;
  std::optional<ObjectModelBuilder> builder_;
  std::uint32_t view_index_ = 0;
  std::uint32_t views_in_model_ = 0;
  std::optional<OrientedBox> box_W_;  // the model's box after the last update
};

}  // namespace graspd::server

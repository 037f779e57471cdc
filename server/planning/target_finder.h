#pragma once
// Finding a call's target in an RGB-D frame: the most confident detection of a
// detector class, or a fixed image box given by the caller. Shared by
// PlanGrasps (generative), BuildObjectModel and TrackGrasp. Thread-safe.

#include <optional>
#include <string>
#include <vector>

#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/detection/object_detector.h"
#include "core/detection/target_in_frame.h"
#include "core/io/rgbd_image.h"
#include "graspd/v1/grasp_planning_service.pb.h"
#include "server/models/pipeline_models.h"

namespace graspd::server {

using graspd::FindTargetInFrame;
using graspd::FoundTarget;
using graspd::TargetSpec;

// INVALID_ARGUMENT naming `field`.class_name / .image_box for an empty or
// unknown class or an empty box, or no target at all; FAILED_PRECONDITION for
// a class target when no detector is loaded.
Result<TargetSpec> ConvertTargetSpec(const v1::Target& target, const PipelineModels& models,
                                     const std::string& field);

// core's FindTargetInFrame with the loaded detector; FAILED_PRECONDITION for a
// class target when none is loaded.
Result<FoundTarget> FindTargetInFrame(const TargetSpec& target, const RgbdImages& images,
                                      const PipelineModels& models, const std::string& field);

}  // namespace graspd::server

#pragma once
// PlanGraspsRequest → what the tabletop planner needs, everything but the
// scene payload (scene_decoding.h decodes that on a worker). Validation names
// the offending field: INVALID_ARGUMENT for malformed values (a class target
// without an RGB-D scene, PLANNER_GENERATIVE on a cloud, PLANNER_MULTI_VIEW on
// an RGB-D frame or without two or more view_poses), UNIMPLEMENTED for a
// planner this build cannot run. Zero-valued gripper / limits / segmentation members take the
// server's defaults. Thread-safe (no shared state).

#include <map>
#include <string>
#include <vector>

#include "core/arms/arm_selector.h"
#include "core/object_segmentation/object_segmenter.h"

#include "core/common/result.h"
#include "core/pipelines/tabletop/tabletop_pipeline.h"
#include "graspd/v1/grasp_planning_service.pb.h"
#include "server/config/server_config.h"

namespace graspd::server {

// The pipeline a PlanGrasps request runs: kBox (A) on any scene; kAntipodalCloud:
// A's segmentation with antipodal grasps per object; kAutoCloud: the same on each object's
// surface completed where the view cannot see it (PlanTabletopAuto); kDetection (B): an RGB-D
// frame with a class target; kGenerative (C): a depth planner on an RGB-D frame; kMultiView:
// pipeline D's multi-view planner on a cloud fused from several views (PLANNER_MULTI_VIEW).
enum class PlanRoute { kBox, kAntipodalCloud, kAutoCloud, kDetection, kGenerative, kMultiView };

struct PlanSettings {
  v1::Planner planner = v1::PLANNER_BOX;  // reported in the response
  PlanRoute route = PlanRoute::kBox;
  TabletopPlannerConfig planner_config;  // server config with the request's overrides
  TabletopRequest request;
  std::string workspace_frame_id;  // empty = the scene's frame
  std::string target_class;        // Target.class_name, when set
  std::map<std::string, SegmentationMethod> method_overrides;
  std::vector<ArmDescription> arms;  // in the scene's frame
  // kMultiView: view_poses (X_FC, two or more) and segmentation.plane_distance_m
  // (0 = capture.default_plane_distance_m).
  std::vector<Pose> view_poses;
  double multi_view_plane_distance_m = 0.0;
};

Result<PlanSettings> ConvertPlanSettings(const v1::PlanGraspsRequest& request,
                                         const ServerConfig& config);

// INVALID_ARGUMENT when the workspace names a frame other than the scene's.
MaybeError CheckWorkspaceFrame(const PlanSettings& settings, const std::string& scene_frame_id);

// A request's override of a server default: 0 keeps `target`, a positive value
// replaces it; negative or non-finite is INVALID_ARGUMENT naming `field`.
MaybeError OverrideUnlessZero(double requested, double& target, const std::string& field);

// Gripper with 0-valued members taken from `defaults`; negative or non-finite
// members, and inconsistent results, are INVALID_ARGUMENT "gripper.<member>".
Result<Gripper> ConvertGripper(const v1::Gripper& gripper, const Gripper& defaults);

}  // namespace graspd::server

// Bytes as a PlanGraspsRequest on the wire, then what the PlanGrasps call does
// with it before planning: ConvertPlanSettings (validation of targets,
// planner, gripper, limits, arms) with the server's default configuration and
// DecodeScene (packed cloud, PCD / PLY bytes, RGB-D images or a scene name).
// Invariants: a decoded scene has consistent sizes; validation either
// succeeds or names the field it refused.
#include <cstdint>

#include "core/common/check.h"
#include "graspd/v1/grasp_planning_service.pb.h"
#include "server/config/server_config.h"
#include "server/conversion/plan_request_conversion.h"
#include "server/conversion/scene_decoding.h"
#include "server/scenes/scene_store.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  graspd::v1::PlanGraspsRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return 0;
  static const graspd::server::ServerConfig config;
  static graspd::server::SceneStore store{graspd::server::SceneStoreLimits{}};
  graspd::Result<graspd::server::PlanSettings> settings =
      graspd::server::ConvertPlanSettings(request, config);
  if (!settings.ok()) {
    GRASPD_CHECK(!settings.error().message.empty());
    return 0;
  }
  graspd::Result<std::shared_ptr<const graspd::PointCloud>> scene =
      graspd::server::DecodeScene(request, store, "fuzz");
  if (!scene.ok()) return 0;
  GRASPD_CHECK(*scene != nullptr && (*scene)->IsConsistent());
  (void)graspd::server::CheckWorkspaceFrame(*settings, (*scene)->frame_id);
  return 0;
}

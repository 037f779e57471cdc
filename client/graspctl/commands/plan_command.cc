#include "client/graspctl/commands/plan_command.h"

#include <CLI/CLI.hpp>

#include <memory>

#include "client/graspctl/commands.h"
#include "client/graspctl/plan_request.h"
#include "client/graspctl/render_ply.h"
#include "client/graspctl/render_png.h"
#include "client/graspctl/response_json.h"
#include "client/graspd_client.h"

namespace graspd::graspctl {

AddedCommand AddPlanCommand(CLI::App& app, GraspctlArgs& args) {
  PlanArgs& plan = args.plan;
  auto text = std::make_shared<PlanOptionText>();
  CLI::App* cmd = app.add_subcommand("plan", "plan grasps on a scene");
  AddPlanOptions(*cmd, plan, *text);
  cmd->add_flag("--json", plan.json, "print the response as JSON (proto field names)");
  cmd->add_option("--png", plan.png_path, "draw boxes and grasps over the cloud");
  cmd->add_option("--ply", plan.ply_path, "write the cloud, objects coloured, grasp markers");
  return {cmd, [&plan, text] { return FinishPlanOptions(plan, *text); }};
}

int RunPlan(const GraspctlArgs& args, std::ostream& out, std::ostream& err) {
  const PlanArgs& plan = args.plan;
  const bool draw = !plan.png_path.empty() || !plan.ply_path.empty();
  Result<LoadedPlan> loaded = LoadPlan(plan, draw);
  if (!loaded.ok()) return ReportLocalError(loaded.error(), err);

  client::GraspdClient client(ClientOptionsFor(args));
  client::CallOptions call;
  call.deadline = std::chrono::milliseconds(plan.deadline_ms);
  call.request_id = plan.request_id;
  graspd::v1::PlanGraspsResponse response;
  const grpc::Status status = client.PlanGrasps(loaded->request, &response, call);
  if (!status.ok()) return ReportRpcError(status, err);
  out << (plan.json ? ResponseToJson(response) + "\n" : ResponseSummary(response));

  const PointCloud* cloud = loaded->cloud ? &*loaded->cloud : nullptr;
  const auto& gripper = loaded->request.gripper();
  if (!plan.png_path.empty()) {
    RenderOptions render;
    if (gripper.finger_width_m() > 0) render.jaw_length_m = gripper.finger_width_m();
    if (MaybeError e = WritePlanPng(plan.png_path, cloud, response, render)) {
      return ReportLocalError(*e, err);
    }
  }
  if (!plan.ply_path.empty()) {
    PlyMarkerOptions markers;
    if (gripper.finger_depth_m() > 0) markers.finger_depth_m = gripper.finger_depth_m();
    if (MaybeError e = WritePlanPly(plan.ply_path, cloud, response, markers)) {
      return ReportLocalError(*e, err);
    }
  }
  return kExitOk;
}

}  // namespace graspd::graspctl

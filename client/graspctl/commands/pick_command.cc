#include "client/graspctl/commands/pick_command.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "client/graspctl/commands.h"
#include "client/graspctl/json_line.h"
#include "client/graspctl/number_list.h"
#include "client/graspctl/plan_request.h"
#include "client/robot_client.h"
#include "core/scene/synthetic_tabletop_scene.h"
#include "proto/convert/pose_conversion.h"

namespace graspd::graspctl {
namespace {

struct PickText {
  PlanOptionText plan;
  std::string place, scene_pose;
};

// "x,y,z" or "x,y,z,qx,qy,qz,qw" → a pose (identity rotation for 3 numbers).
std::string ParsePoseList(const std::string& text, const char* flag,
                          std::optional<std::array<double, 7>>& out) {
  if (text.empty()) return "";
  std::string why;
  std::optional<std::vector<double>> v = ParseNumberList(text, 3, 7, &why);
  if (!v || (v->size() != 3 && v->size() != 7)) {
    return UsageError(std::string(flag) + ": " + (v ? "give 3 or 7 numbers" : why));
  }
  std::array<double, 7> pose{0, 0, 0, 0, 0, 0, 1};
  std::copy(v->begin(), v->end(), pose.begin());
  out = pose;
  return "";
}

std::string FinishPick(GraspctlArgs& args, const PickText& text) {
  std::string problem = FinishPlanOptions(args.pick_plan, text.plan);
  if (problem.empty()) problem = ParsePoseList(text.place, "--place", args.pick.place);
  if (problem.empty()) {
    problem = ParsePoseList(text.scene_pose, "--scene-pose", args.pick.scene_pose);
  }
  args.pick.deadline_ms = std::max(args.pick.deadline_ms, args.pick_plan.deadline_ms);
  return problem;
}

void ToProtoPoseArray(const std::array<double, 7>& p, v1::Pose& out) {
  out.mutable_position()->set_x(p[0]);
  out.mutable_position()->set_y(p[1]);
  out.mutable_position()->set_z(p[2]);
  out.mutable_orientation()->set_x(p[3]);
  out.mutable_orientation()->set_y(p[4]);
  out.mutable_orientation()->set_z(p[5]);
  out.mutable_orientation()->set_w(p[6]);
}

void PrintProgress(const v1::PickResponse& progress, std::ostream& out) {
  char line[160];
  std::snprintf(line, sizeof line, "%8.1f ms  %-8s %-6s", progress.elapsed_ms(),
                v1::PickStage_Name(progress.stage()).substr(11).c_str(), progress.arm().c_str());
  out << line << (progress.message().empty() ? "" : "  " + progress.message());
  if (progress.stage() == v1::PICK_STAGE_GRASPED || progress.stage() == v1::PICK_STAGE_MISSED) {
    std::snprintf(line, sizeof line, "  (width %.1f mm, grip %s)",
                  progress.gripper_width_m() * 1000.0, progress.grip_detected() ? "yes" : "no");
    out << line;
  }
  out << "\n" << std::flush;
}

}  // namespace

AddedCommand AddPickCommand(CLI::App& app, GraspctlArgs& args) {
  PickArgs& pick = args.pick;
  auto text = std::make_shared<PickText>();
  CLI::App* cmd = app.add_subcommand("pick", "ask an attached robot to pick (RobotService.Pick)");
  AddPlanOptions(*cmd, args.pick_plan, text->plan);
  cmd->add_option("--robot", pick.robot, "the robot's name")->required();
  cmd->add_option("--place", text->place, "place pose x,y,z[,qx,qy,qz,qw] in the cell frame");
  cmd->add_option("--scene-pose", text->scene_pose,
                  "the scene frame in the cell frame: x,y,z,qx,qy,qz,qw");
  cmd->add_option("--speed", pick.speed_scale, "fraction of the cell's caps (0 = default)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--lift-m", pick.lift_m, "lift height (0 = the cell's default)");
  return {cmd, [&args, text] { return FinishPick(args, *text); }};
}

int RunPick(const GraspctlArgs& args, std::ostream& out, std::ostream& err) {
  Result<LoadedPlan> loaded = LoadPlan(args.pick_plan, false);
  if (!loaded.ok()) return ReportLocalError(loaded.error(), err);
  v1::PickRequest request;
  request.set_robot(args.pick.robot);
  *request.mutable_plan() = std::move(loaded->request);
  if (args.pick.scene_pose) {
    ToProtoPoseArray(*args.pick.scene_pose, *request.mutable_scene_pose());
  } else if (args.pick_plan.scene.example) {
    // The synthetic scene's table frame is the cell frame.
    TabletopSceneConfig config;
    config.seed = args.pick_plan.scene.example_seed;
    ToProtoPose(SceneCameraPose(config), *request.mutable_scene_pose());
  }
  if (args.pick.place) ToProtoPoseArray(*args.pick.place, *request.mutable_place_pose());
  request.set_speed_scale(args.pick.speed_scale);
  request.set_lift_m(args.pick.lift_m);

  client::ClientOptions options = ClientOptionsFor(args);
  options.default_deadline = std::chrono::milliseconds(args.pick.deadline_ms);
  client::RobotClient robots(options);
  v1::PickStage last = v1::PICK_STAGE_UNSPECIFIED;
  const bool json = args.pick_plan.json;
  const grpc::Status status = robots.Pick(request, [&](const v1::PickResponse& progress) {
    last = progress.stage();
    if (json) {
      out << ToJsonLine(progress) << "\n";
    } else {
      PrintProgress(progress, out);
    }
  });
  if (!status.ok()) return ReportRpcError(status, err);
  return last == v1::PICK_STAGE_FAILED ? kExitRpcError : kExitOk;
}

}  // namespace graspd::graspctl

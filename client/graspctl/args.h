#pragma once
// graspctl's command line, parsed into plain structs so it can be tested
// without a server. ParseGraspctlArgs never exits the process: help and usage
// errors come back as an outcome with the text and the exit code (0 for help,
// 2 for bad usage). The commands and their flags: client/graspctl/commands/.

#include <optional>
#include <string>

#include "client/graspctl/commands/batch_command.h"
#include "client/graspctl/commands/bench_command.h"
#include "client/graspctl/commands/capture_command.h"
#include "client/graspctl/commands/demo_command.h"
#include "client/graspctl/commands/estop_command.h"
#include "client/graspctl/commands/eval_cornell_command.h"
#include "client/graspctl/commands/make_scene_command.h"
#include "client/graspctl/commands/pick_command.h"
#include "client/graspctl/commands/robots_command.h"
#include "client/graspctl/commands/upload_command.h"
#include "client/graspctl/connection_args.h"
#include "client/graspctl/number_list.h"  // ParseNumberList, for the flags' comma lists
#include "client/graspctl/plan_options.h"

namespace graspd::graspctl {

enum class Command {
  kHealth,
  kPlan,
  kUpload,
  kMakeScene,
  kBench,
  kDemo,
  kEvalCornell,
  kCapture,
  kPick,
  kRobots,
  kEstop,
  kBatch,
  kDeleteScene,
};

// Every command's arguments; only those of `command` are meaningful.
struct GraspctlArgs {
  std::string server = "127.0.0.1:50051";
  ConnectionArgs connection;  // --tls*, --token-file / GRASPD_TOKEN
  Command command = Command::kHealth;
  int health_deadline_ms = 5'000;
  PlanArgs plan;
  UploadArgs upload;
  std::string delete_scene;  // delete-scene NAME
  MakeSceneArgs make_scene;
  BenchArgs bench;
  DemoArgs demo;
  EvalCornellArgs eval_cornell;
  CaptureArgs capture;
  PlanArgs pick_plan;  // the scene and target of a pick
  PickArgs pick;
  RobotsArgs robots;
  EstopArgs estop;
  BatchArgs batch;
};

struct ParseOutcome {
  std::optional<GraspctlArgs> args;  // set when the command should run
  int exit_code = 0;                 // when args is empty: 0 help, 2 usage error
  std::string message;               // help text or "error: INVALID_ARGUMENT: ..."
};

ParseOutcome ParseGraspctlArgs(int argc, const char* const* argv);

}  // namespace graspd::graspctl

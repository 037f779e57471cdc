#include "client/graspctl/command_table.h"

#include "client/graspctl/commands/batch_command.h"
#include "client/graspctl/commands/bench_command.h"
#include "client/graspctl/commands/capture_command.h"
#include "client/graspctl/commands/delete_scene_command.h"
#include "client/graspctl/commands/demo_command.h"
#include "client/graspctl/commands/estop_command.h"
#include "client/graspctl/commands/eval_cornell_command.h"
#include "client/graspctl/commands/health_command.h"
#include "client/graspctl/commands/make_scene_command.h"
#include "client/graspctl/commands/pick_command.h"
#include "client/graspctl/commands/plan_command.h"
#include "client/graspctl/commands/robots_command.h"
#include "client/graspctl/commands/upload_command.h"

namespace graspd::graspctl {

std::span<const CommandSpec> GraspctlCommands() {
  static constexpr CommandSpec kCommands[] = {
      {Command::kHealth, AddHealthCommand, RunHealth},
      {Command::kPlan, AddPlanCommand, RunPlan},
      {Command::kUpload, AddUploadCommand, RunUpload},
      {Command::kDeleteScene, AddDeleteSceneCommand, RunDeleteScene},
      {Command::kMakeScene, AddMakeSceneCommand, RunMakeScene},
      {Command::kBench, AddBenchCommand, RunBenchCommand},
      {Command::kDemo, AddDemoCommand, RunDemo},
      {Command::kEvalCornell, AddEvalCornellCommand, RunEvalCornell},
      {Command::kCapture, AddCaptureCommand, RunCapture},
      {Command::kBatch, AddBatchCommand, RunBatch},
      {Command::kPick, AddPickCommand, RunPick},
      {Command::kRobots, AddRobotsCommand, RunRobots},
      {Command::kEstop, AddEstopCommand, RunEstop},
  };
  return kCommands;
}

}  // namespace graspd::graspctl

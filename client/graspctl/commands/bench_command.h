#pragma once
// `graspctl bench (scene and planning options as for plan) [--clients N]
//     [--duration-s S] [--mix plan=8,health=1,upload=1] [--server-pid PID
//     [--memory-before-s S] [--memory-after-s S]] [--json]`:
// a load test (client/graspctl/bench.h) and its report; exit 0 only when
// every call succeeded.

#include <ostream>
#include <string>

#include "client/graspctl/command.h"
#include "client/graspctl/plan_options.h"

namespace graspd::graspctl {

struct BenchArgs {
  PlanArgs plan;  // scene, planner, gripper ... of each call
  int clients = 1;
  double duration_s = 5.0;
  bool json = false;
  std::string mix = "plan=1";                          // client/graspctl/load_mix.h
  int server_pid = 0;                                  // > 0: sample the server's VmRSS (same host)
  double memory_before_s = 1.0, memory_after_s = 3.0;  // idle sampling around the load
};

AddedCommand AddBenchCommand(CLI::App& app, GraspctlArgs& args);
int RunBenchCommand(const GraspctlArgs& args, std::ostream& out, std::ostream& err);

}  // namespace graspd::graspctl

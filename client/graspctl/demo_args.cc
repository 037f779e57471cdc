#include "client/graspctl/demo_args.h"

#include <CLI/CLI.hpp>

namespace graspd::graspctl {

CLI::App* AddDemoCommand(CLI::App& app, DemoArgs& args) {
  CLI::App* demo = app.add_subcommand("demo", "grasp and contact maps from a demonstration");
  demo->add_option("--setup", args.setup_path, "set-up JSON (see demo_setup.h)")->required();
  demo->add_option("--frames", args.frames_dir, "folder of PNG/JPEG marker frames, or a video");
  demo->add_option("--fps", args.fps,
                   "frame rate for a folder without timestamps.txt (default 30) or a video "
                   "(default: its own)")
      ->check(CLI::PositiveNumber);
  demo->add_option("--glove-csv", args.glove_csv, "glove samples: t,<finger>_x,_y,_z,...");
  demo->add_option("--glove-bvh", args.glove_bvh, "glove samples from a hand skeleton BVH");
  demo->add_option("--object-mesh", args.object_meshes, "NAME=FILE: mesh of part NAME");
  demo->add_option("--object-motion", args.object_motions, "NAME=FILE.bvh: pose track of NAME");
  demo->add_option("--mocap-metres-per-unit", args.mocap_metres_per_unit,
                   "BVH length unit in metres (e.g. 0.1 for decimetres)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  demo->add_option("--stride", args.stride, "send every Nth BVH frame")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  demo->add_option("--out", args.out_dir, "output folder (PLY, PNG, trajectories.json)")
      ->required();
  demo->add_flag("--json", args.json, "print the result summary as JSON");
  demo->add_option("--deadline-ms", args.deadline_ms)->capture_default_str();
  return demo;
}

bool SplitAssignment(const std::string& text, std::string* name, std::string* value) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) return false;
  *name = text.substr(0, eq);
  *value = text.substr(eq + 1);
  return true;
}

std::string CheckDemoArgs(const DemoArgs& args) {
  auto usage = [](const std::string& what) { return "error: INVALID_ARGUMENT: " + what; };
  const bool frames = !args.frames_dir.empty();
  const bool motion = !args.object_motions.empty();
  if (frames == motion) return usage("exactly one of --frames, --object-motion is required");
  if (!args.glove_csv.empty() && !args.glove_bvh.empty()) {
    return usage("at most one of --glove-csv, --glove-bvh");
  }
  std::string name, value;
  for (const std::string& m : args.object_meshes) {
    if (!SplitAssignment(m, &name, &value)) return usage("--object-mesh: expected NAME=FILE");
  }
  for (const std::string& m : args.object_motions) {
    if (!SplitAssignment(m, &name, &value)) return usage("--object-motion: expected NAME=FILE");
  }
  return "";
}

}  // namespace graspd::graspctl

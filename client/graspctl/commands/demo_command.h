#pragma once
// `graspctl demo`: analyse a recorded demonstration with
// DemonstrationService.AnalyzeDemonstration (pipeline E).
//
//   graspctl --server ADDR demo --setup SETUP.json
//       (--frames DIR|VIDEO [--fps N] | --object-motion NAME=FILE.bvh ...)
//       [--glove-csv FILE | --glove-bvh FILE] [--object-mesh NAME=FILE ...]
//       [--mocap-metres-per-unit 1] [--stride 1] --out DIR [--json]
//
// --frames: PNG/JPEG files of DIR in name order; times from DIR/timestamps.txt
// (one number of seconds per line, in the same order) or k / --fps (default
// 30); or a video file (OpenCV videoio), timed by the container or k / --fps.
// --glove-csv: a header `t,thumb_x,thumb_y,thumb_z,index_x,...` (finger names
// from the column prefixes, metres in the glove frame G), then one row per sample.
// --glove-bvh: fingertips of a hand skeleton (core/mocap): relative to the
// hand's root (G = the root) for the marker source, in the BVH world for mocap.
// --object-motion: a part's pose track from a one-joint BVH (mocap source;
// all tracks are sent frame by frame as object_poses). BVH lengths are
// multiplied by --mocap-metres-per-unit; --stride sends every Nth BVH frame.
// The setup file's format is documented in demo_setup.h.

#include <ostream>
#include <string>
#include <vector>

#include "client/graspctl/command.h"

namespace graspd::graspctl {

struct DemoArgs {
  std::string setup_path;
  std::string frames_dir;
  double fps = 0.0;  // 0: folder 30 Hz, video its own rate
  std::string glove_csv;
  std::string glove_bvh;
  std::vector<std::string> object_meshes;   // NAME=FILE
  std::vector<std::string> object_motions;  // NAME=FILE.bvh
  double mocap_metres_per_unit = 1.0;
  int stride = 1;
  std::string out_dir;
  bool json = false;
  int deadline_ms = 600'000;
};

AddedCommand AddDemoCommand(CLI::App& app, GraspctlArgs& args);
int RunDemo(const GraspctlArgs& args, std::ostream& out, std::ostream& err);

}  // namespace graspd::graspctl

#pragma once
// `graspctl capture`: send a phone capture to CaptureService.ReconstructCapture
// (pipeline D) and print the cleaned object, the ground plane and the grasps.
//
//   graspctl --server ADDR capture DIR|FILE [--meters-per-unit S] [--max-frames N]
//       [--ply OUT.ply] [--json] [--deadline-ms MS]
//
// DIR|FILE: a nerfstudio / instant-ngp folder (or its transforms.json), an
// ARKit-style capture (docs/arkit_capture.md: a folder with capture.json, or
// the file), or a plain .ply cloud (sent as a cloud capture). Frames whose
// image is missing are skipped and listed on stderr. --meters-per-unit scales
// the capture's units to metres (default: what the capture states — ARKit is
// in metres — else 1; NeRF captures need it); --max-frames sends only the first
// N frames (0 = all); --ply writes the cleaned object cloud.

#include <cstdint>
#include <ostream>
#include <string>

#include "client/graspctl/command.h"

namespace graspd::graspctl {

struct CaptureArgs {
  std::string path;
  double meters_per_unit = 0.0;  // 0 = from the capture, else 1
  std::uint32_t max_frames = 0;  // 0 = all
  std::string ply_path;
  bool json = false;
  int deadline_ms = 600'000;
};

AddedCommand AddCaptureCommand(CLI::App& app, GraspctlArgs& args);
int RunCapture(const GraspctlArgs& args, std::ostream& out, std::ostream& err);

}  // namespace graspd::graspctl

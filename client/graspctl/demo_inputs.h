#pragma once
// The recorded inputs of `graspctl demo` (see commands/demo_command.h for the formats):
// marker frames from a folder, glove samples from CSV or BVH, object pose
// tracks from BVH. Errors: INVALID_ARGUMENT naming the file (and line).
// Thread-safe (no shared state).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/geometry.h"
#include "core/common/result.h"

namespace graspd::graspctl {

struct FrameFile {
  double t_s = 0;
  std::string path;
};

// Image files (.png, .jpg, .jpeg) of `dir` in name order, timed by
// dir/timestamps.txt when present (one line per image), else k / fps.
Result<std::vector<FrameFile>> ListFrames(const std::string& dir, double fps);

struct GloveSamples {
  std::vector<std::string> fingers;
  std::vector<double> t_s;
  std::vector<std::vector<Eigen::Vector3d>> p_GF;  // per sample, per finger
};

Result<GloveSamples> ReadGloveCsv(const std::string& path);

// Thumb, index and middle tips (core/mocap defaults) every `stride` frames;
// relative to the skeleton's root when `relative_to_root`.
Result<GloveSamples> ReadGloveBvh(const std::string& path, double metres_per_unit, int stride,
                                  bool relative_to_root);

struct ObjectMotion {
  std::string name;
  std::vector<double> t_s;
  std::vector<Pose> X_WP;
};

Result<ObjectMotion> ReadObjectMotion(const std::string& name, const std::string& path,
                                      double metres_per_unit, int stride);

}  // namespace graspd::graspctl

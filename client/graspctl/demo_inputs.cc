#include "client/graspctl/demo_inputs.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/io/cloud_file.h"
#include "core/mocap/bvh.h"

namespace graspd::graspctl {
namespace {

namespace fs = std::filesystem;

bool ParseNumber(const std::string& text, double* v) {
  std::size_t start = text.find_first_not_of(" \t\r");
  std::size_t end = text.find_last_not_of(" \t\r");
  if (start == std::string::npos) return false;
  const char* first = text.data() + start;
  const char* last = text.data() + end + 1;
  auto [ptr, ec] = std::from_chars(first, last, *v);
  return ec == std::errc() && ptr == last && std::isfinite(*v);
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  return cells;
}

std::string Trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

}  // namespace

Result<std::vector<FrameFile>> ListFrames(const std::string& dir, double fps) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return InvalidArgument(dir, "not a folder");
  std::vector<std::string> paths;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  if (paths.empty()) return InvalidArgument(dir, "no .png/.jpg frames");
  std::vector<FrameFile> frames;
  const fs::path stamps = fs::path(dir) / "timestamps.txt";
  std::vector<double> times;
  if (fs::exists(stamps)) {
    Result<std::string> text = ReadFileToString(stamps.string());
    if (!text.ok()) return text.error();
    std::stringstream lines(*text);
    std::string line;
    while (std::getline(lines, line)) {
      if (Trim(line).empty()) continue;
      double t = 0;
      if (!ParseNumber(line, &t)) {
        return InvalidArgument(stamps.string(), "line " + std::to_string(times.size() + 1) +
                                                    ": not a number of seconds");
      }
      times.push_back(t);
    }
    if (times.size() != paths.size()) {
      return InvalidArgument(stamps.string(), std::to_string(times.size()) + " times for " +
                                                  std::to_string(paths.size()) + " frames");
    }
  }
  for (std::size_t k = 0; k < paths.size(); ++k) {
    frames.push_back({times.empty() ? static_cast<double>(k) / fps : times[k], paths[k]});
  }
  return frames;
}

Result<GloveSamples> ReadGloveCsv(const std::string& path) {
  Result<std::string> text = ReadFileToString(path);
  if (!text.ok()) return text.error();
  std::stringstream lines(*text);
  std::string line;
  GloveSamples out;
  if (!std::getline(lines, line)) return InvalidArgument(path, "empty file");
  const std::vector<std::string> header = SplitCsv(line);
  if (header.size() < 4 || (header.size() - 1) % 3 != 0 || Trim(header[0]) != "t") {
    return InvalidArgument(path, "header must be t,<finger>_x,<finger>_y,<finger>_z,...");
  }
  for (std::size_t c = 1; c < header.size(); c += 3) {
    const std::string x = Trim(header[c]);
    const std::string finger = x.size() > 2 ? x.substr(0, x.size() - 2) : "";
    if (finger.empty() || x.substr(x.size() - 2) != "_x" || Trim(header[c + 1]) != finger + "_y" ||
        Trim(header[c + 2]) != finger + "_z") {
      return InvalidArgument(path, "header column " + std::to_string(c + 1) +
                                       ": expected <finger>_x,<finger>_y,<finger>_z");
    }
    out.fingers.push_back(finger);
  }
  int line_number = 1;
  while (std::getline(lines, line)) {
    ++line_number;
    if (Trim(line).empty()) continue;
    const std::vector<std::string> cells = SplitCsv(line);
    std::vector<double> v(cells.size());
    bool ok = cells.size() == header.size();
    for (std::size_t c = 0; ok && c < cells.size(); ++c) ok = ParseNumber(cells[c], &v[c]);
    if (!ok) {
      return InvalidArgument(path, "line " + std::to_string(line_number) + ": expected " +
                                       std::to_string(header.size()) + " numbers");
    }
    out.t_s.push_back(v[0]);
    std::vector<Eigen::Vector3d> tips;
    for (std::size_t c = 1; c < v.size(); c += 3) tips.emplace_back(v[c], v[c + 1], v[c + 2]);
    out.p_GF.push_back(std::move(tips));
  }
  return out;
}

Result<GloveSamples> ReadGloveBvh(const std::string& path, double metres_per_unit, int stride,
                                  bool relative_to_root) {
  Result<std::string> text = ReadFileToString(path);
  if (!text.ok()) return text.error();
  Result<BvhMotion> motion = ReadBvh(*text, path);
  if (!motion.ok()) return motion.error();
  FingertipOptions options;
  options.metres_per_unit = metres_per_unit;
  options.relative_to_root = relative_to_root;
  Result<FingertipTrack> track = FingertipPositions(*motion, options);
  if (!track.ok()) return track.error();
  GloveSamples out;
  for (const std::string& joint : track->tip_joints) {
    std::string name = joint;
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    out.fingers.push_back(name.find("thumb") != std::string::npos   ? "thumb"
                          : name.find("index") != std::string::npos ? "index"
                          : name.find("mid") != std::string::npos   ? "middle"
                                                                    : joint);
  }
  for (std::size_t k = 0; k < track->positions.size(); k += static_cast<std::size_t>(stride)) {
    out.t_s.push_back(static_cast<double>(k) * track->frame_time_s);
    out.p_GF.push_back(track->positions[k]);
  }
  return out;
}

Result<ObjectMotion> ReadObjectMotion(const std::string& name, const std::string& path,
                                      double metres_per_unit, int stride) {
  Result<std::string> text = ReadFileToString(path);
  if (!text.ok()) return text.error();
  Result<BvhMotion> motion = ReadBvh(*text, path);
  if (!motion.ok()) return motion.error();
  const std::vector<Pose> poses = RootPoses(*motion, metres_per_unit);
  ObjectMotion out;
  out.name = name;
  for (std::size_t k = 0; k < poses.size(); k += static_cast<std::size_t>(stride)) {
    out.t_s.push_back(static_cast<double>(k) * motion->frame_time_s);
    out.X_WP.push_back(poses[k]);
  }
  return out;
}

}  // namespace graspd::graspctl

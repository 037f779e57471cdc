#pragma once
// One capture-file fuzz input: the bytes become `file_name` in a per-process temp folder that holds
// two images, images/a.png and images/b.jpg (empty: only their presence matters), because the
// readers take a path and resolve frames' images next to the file. The folder is made under
// $TMPDIR, which scripts/fuzz_test.sh points at its own work folder and removes (libFuzzer ends
// without running atexit handlers). Invariants of a parsed capture: a camera of positive size and
// focal length; every kept frame's image exists and its camera_to_world converts to a pose.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/capture/files/capture_files.h"
#include "core/common/check.h"

namespace graspd::fuzz {

using CaptureReader = Result<CaptureFileSet> (*)(const std::string& path);

inline int FuzzCaptureFile(const std::uint8_t* data, std::size_t size, const char* file_name,
                           CaptureReader read) {
  namespace fs = std::filesystem;
  static const fs::path folder = [] {
    std::string pattern = (fs::temp_directory_path() / "graspd_capture_fuzz_XXXXXX").string();
    GRASPD_CHECK(mkdtemp(pattern.data()) != nullptr);
    const fs::path made(pattern);
    fs::create_directories(made / "images");
    std::ofstream(made / "images" / "a.png").put('\0');
    std::ofstream(made / "images" / "b.jpg").put('\0');
    return made;
  }();
  const fs::path path = folder / file_name;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  Result<CaptureFileSet> set = read(path.string());
  if (!set.ok()) return 0;
  const PinholeIntrinsics& camera = set->camera.intrinsics;
  GRASPD_CHECK(camera.width_px >= 1 && camera.height_px >= 1);
  GRASPD_CHECK(camera.fx_px > 0 && camera.fy_px > 0);
  for (const CaptureFrameFile& frame : set->frames) {
    GRASPD_CHECK(fs::exists(frame.image_path));
    GRASPD_CHECK(CameraToWorldToPose(frame.camera_to_world, set->convention, 1.0, "frame").ok());
  }
  return 0;
}

}  // namespace graspd::fuzz

#include "tests/support/phone_capture.h"

#include "core/capture/files/capture_files.h"
#include "tests/support/test_data.h"

namespace graspd::testing {

std::filesystem::path FoxCaptureDir() { return DataPath("phone/instant_ngp_fox"); }

Result<PhoneCapture> LoadFoxCapture(std::size_t max_frames) {
  Result<CaptureFileSet> files = ReadTransformsJson((FoxCaptureDir() / "transforms.json").string());
  if (!files.ok()) return files.error();
  Result<std::vector<CaptureFrame>> frames =
      LoadCaptureFrames(*files, kFoxMetersPerUnit, max_frames);
  if (!frames.ok()) return frames.error();
  PhoneCapture capture;
  capture.camera = files->camera;
  capture.frames = std::move(*frames);
  capture.skipped = files->skipped.size();
  return capture;
}

}  // namespace graspd::testing

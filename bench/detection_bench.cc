// Pipeline B detector: Yolo-Fastest v1.1 (regular and XL) per image on the
// TUM RGB-D colour frame (640x480), resize and letterbox, 1 and 2 OpenCV
// threads. Time per Detect call = preprocessing + forward + decoding + NMS.
// Run: detection_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "core/detection/object_detector.h"
#include "core/io/rgbd_image.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using ::graspd::testing::DataDir;

std::string ReadAll(const std::filesystem::path& path) {
  std::string bytes;
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    char buffer[1 << 16];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), f)) > 0;)
      bytes.append(buffer, n);
    std::fclose(f);
  }
  return bytes;
}

const ColorImage* TumColor() {
  static const std::unique_ptr<ColorImage> image = [] {
    const std::string png = ReadAll(DataDir() / "rgbd/open3d/TUM_color.png");
    const std::string zeros(640 * 480 * 2, '\0');
    const ImageView depth{640, 480, ImageEncoding::kDepthU16, zeros};
    const ImageView color{0, 0, ImageEncoding::kPng, png};
    auto images = DecodeRgbd(depth, &color, PinholeIntrinsics{640, 480, 525, 525, 319.5, 239.5});
    return images.ok() && images->color ? std::make_unique<ColorImage>(*images->color) : nullptr;
  }();
  return image.get();
}

// Args: variant (0 = regular, 1 = XL), OpenCV threads, letterbox (0/1).
void BM_Detect(benchmark::State& state) {
  const bool xl = state.range(0) == 1;
  const std::string dir = (DataDir() / "detector/yolo-fastest-1.1").string() + "/";
  const std::string stem = xl ? "yolo-fastest-1.1-xl" : "yolo-fastest-1.1";
  DetectorConfig config;
  config.model_path = dir + stem + ".weights";
  config.config_path = dir + stem + ".cfg";
  config.names_path = dir + "coco.names";
  config.threads = static_cast<int>(state.range(1));  // process-wide; set per case
  config.letterbox = state.range(2) == 1;
  auto detector = ObjectDetector::Load(config);
  const ColorImage* image = TumColor();
  if (!detector.ok() || image == nullptr) {
    state.SkipWithError(detector.ok() ? "TUM_color.png not found"
                                      : detector.error().ToString().c_str());
    return;
  }
  std::size_t detections = 0;
  for (auto _ : state) {
    auto result = (*detector)->Detect(*image);
    if (!result.ok()) {
      state.SkipWithError(result.error().ToString().c_str());
      return;
    }
    detections = result->size();
    benchmark::DoNotOptimize(result);
  }
  state.counters["detections"] = static_cast<double>(detections);
}

BENCHMARK(BM_Detect)
    ->ArgNames({"xl", "threads", "letterbox"})
    ->Args({0, 1, 0})
    ->Args({1, 1, 0})
    ->Args({0, 2, 0})
    ->Args({1, 2, 0})
    ->Args({1, 1, 1})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace graspd

BENCHMARK_MAIN();

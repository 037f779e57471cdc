// Pipeline C: the GR-ConvNet runner (forward pass and whole depth pipeline at
// 224 and 300 px crops, 1 and 2 threads), the analytic planner, and the peak
// search in a box. Baseline in the same run: OpenCV DNN's bare forward pass
// on the same model (BM_OpenCvForward).
//
//   build-gen/bench/generative_bench --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/generative/cornell_sample.h"
#include "core/generative/depth_grasp_planner.h"
#include "core/generative/peak_search.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

const std::string kData = ::graspd::testing::DataDir().string();
const std::string kModelDir = kData + "/models/grconvnet3_cornell_rgbd_ch16";
const std::string kCard =
    ::graspd::testing::SourcePath("models/grconvnet3_cornell_rgbd_ch16/model_card.yaml");

const CornellSample* Sample() {
  static const CornellSample* sample = [] {
    auto s = LoadCornellSample(kData + "/cornell", "pcd0100");
    return s.ok() ? new CornellSample(std::move(*s)) : nullptr;
  }();
  return sample;
}

const DepthGraspPlanner* Network(int threads) {
  static std::unique_ptr<DepthGraspPlanner> planners[3];
  if (!planners[threads]) {
    auto p = LoadGenerativePlanner(GenerativeModelSpec{kModelDir, kCard, threads});
    if (p.ok()) planners[threads] = std::move(*p);
  }
  return planners[threads].get();
}

DepthPlanRequest CropRequest(const CornellSample& s, int crop) {
  DepthPlanRequest r;
  r.depth = &s.images.depth;
  r.color = &*s.images.color;
  r.intrinsics = s.images.intrinsics;
  r.crop_center_px = MeanOfVertices(s.positives);
  r.crop_size_px = crop;
  r.max_grasps = 1;
  r.gripper.max_opening_m = 1.0;
  return r;
}

// Whole depth pipeline (pre-processing, forward, post-processing, peaks, lift).
void BM_NetworkPipeline(benchmark::State& state) {
  const int crop = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(1));
  const CornellSample* s = Sample();
  const DepthGraspPlanner* planner = Network(threads);
  if (s == nullptr || planner == nullptr) return state.SkipWithError("data or model missing");
  const DepthPlanRequest r = CropRequest(*s, crop);
  double forward_ms = 0, pre_ms = 0, post_ms = 0;
  for (auto _ : state) {
    auto res = planner->Plan(r);
    if (!res.ok()) return state.SkipWithError(res.error().ToString().c_str());
    pre_ms += res->timings[0].ms;
    forward_ms += res->timings[1].ms;
    post_ms += res->timings[2].ms;
    benchmark::DoNotOptimize(res->grasps_C.data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["forward_ms"] = forward_ms / n;
  state.counters["preprocess_ms"] = pre_ms / n;
  state.counters["postprocess_ms"] = post_ms / n;
}
BENCHMARK(BM_NetworkPipeline)
    ->Args({224, 1})
    ->Args({224, 2})
    ->Args({300, 1})
    ->Args({300, 2})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// Baseline: OpenCV DNN's forward pass on a 224x224 blob, nothing else.
void BM_OpenCvForward(benchmark::State& state) {
  cv::setNumThreads(static_cast<int>(state.range(0)));
  cv::dnn::Net net;
  try {
    net = cv::dnn::readNetFromONNX(kModelDir + "/model.onnx");
  } catch (const cv::Exception&) {
    return state.SkipWithError("model missing");
  }
  const int shape[] = {1, 4, 224, 224};
  cv::Mat blob(4, shape, CV_32F);
  cv::randu(blob, -0.5, 0.5);
  std::vector<cv::Mat> out;
  const std::vector<std::string> names{"pos", "cos", "sin", "width"};
  net.setInput(blob, "input");
  net.forward(out, names);  // plan the net once
  for (auto _ : state) {
    net.setInput(blob, "input");
    net.forward(out, names);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_OpenCvForward)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_AnalyticPlanner(benchmark::State& state) {
  const CornellSample* s = Sample();
  if (s == nullptr) return state.SkipWithError("data missing");
  auto planner = MakeAnalyticDepthPlanner();
  DepthPlanRequest r = CropRequest(*s, static_cast<int>(state.range(0)));
  if (state.range(0) == 0) {
    r.crop_center_px.reset();  // whole image
  }
  cv::setNumThreads(1);
  for (auto _ : state) {
    auto res = planner->Plan(r);
    if (!res.ok()) return state.SkipWithError(res.error().ToString().c_str());
    benchmark::DoNotOptimize(res->grasps_C.data());
  }
}
BENCHMARK(BM_AnalyticPlanner)->Arg(224)->Arg(300)->Arg(0)->Unit(benchmark::kMillisecond);

// Peaks of a smooth 640x480 quality map in a box (min distance 20 px, as GR-ConvNet).
void BM_PeakSearchInBox(benchmark::State& state) {
  cv::setNumThreads(1);
  cv::Mat noise(480, 640, CV_32F), quality;
  cv::randu(noise, 0, 1);
  cv::GaussianBlur(noise, quality, cv::Size(0, 0), 6);
  cv::normalize(quality, quality, 0, 1, cv::NORM_MINMAX);
  const MapView map{quality.ptr<float>(), quality.cols, quality.rows, quality.step1()};
  const int side = static_cast<int>(state.range(0));
  const ImageBox box{320 - side / 2, 240 - side / 2, side, side};
  PeakSearchOptions options;
  options.min_distance_px = 20;
  options.threshold = 0.2f;
  options.max_peaks = static_cast<std::size_t>(state.range(1));
  std::size_t found = 0;
  for (auto _ : state) {
    const auto peaks = FindPeaks(map, box, options);
    found = peaks.size();
    benchmark::DoNotOptimize(peaks.data());
  }
  state.counters["peaks"] = static_cast<double>(found);
}
BENCHMARK(BM_PeakSearchInBox)
    ->Args({100, 1})
    ->Args({224, 1})
    ->Args({224, 16})
    ->Args({400, 16})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace graspd

BENCHMARK_MAIN();

// Pipeline D (phone capture) benchmarks.
//
// kNN outlier removal (k = 10, epsilon = 5 mm) on 100,000 real points: the
// finite points of PCL's table_scene_mug_stereo_textured.pcd (a stereo
// tabletop scene in metres), every n-th one to 100k. Baselines on the SAME
// cloud in the same run: PCL's StatisticalOutlierRemoval (setMeanK(10),
// setStddevMulThresh(1.0); a different threshold rule at the same kNN cost)
// and PCL's kd-tree (nearestKSearch, k + 1) with our fixed-epsilon rule (the
// same answer as ours: the counter `same_as_ours` checks it).
//
// Stages on the fox capture (every other frame, as the fox test): structure
// from motion once (untimed setup) then, per virtual view, render, inpaint and
// plan (the analytic depth planner), and ReconstructCapture end to end from
// the frames and from the reconstructed cloud. ReconstructSparse alone on all
// 50 fox frames (BM_SparseReconstructionFox), the frames decoded once.
#include <benchmark/benchmark.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "core/capture/knn_outlier_filter.h"
#include "core/capture/virtual_depth_camera.h"
#include "core/capture/virtual_views.h"
#include "core/io/cloud_file.h"
#include "core/pipelines/capture/capture_pipeline.h"
#include "tests/support/test_data.h"
#ifdef GRASPD_CAPTURE_BENCH_FOX
#include <sys/resource.h>

#include "core/capture/sfm/sfm_frame_pairs.h"
#include "core/capture/sfm/sparse_reconstruction.h"
#include "tests/support/phone_capture.h"
#endif

namespace graspd {
namespace {

using ::graspd::testing::DataDir;

const std::vector<Eigen::Vector3f>& Points100k() {
  static const std::vector<Eigen::Vector3f> points = [] {
    const std::string path =
        (DataDir() / "clouds/pcl/table_scene_mug_stereo_textured.pcd").string();
    Result<std::string> bytes = ReadFileToString(path);
    if (!bytes.ok()) throw std::runtime_error(bytes.error().ToString());
    Result<PointCloud> cloud = ReadPcd(*bytes, path);
    if (!cloud.ok()) throw std::runtime_error(cloud.error().ToString());
    std::vector<Eigen::Vector3f> finite;
    for (const Eigen::Vector3f& p : cloud->points) {
      if (IsFinite(p)) finite.push_back(p);
    }
    if (finite.size() < 100000) throw std::runtime_error("fewer than 100k finite points");
    std::vector<Eigen::Vector3f> out;
    const double stride = static_cast<double>(finite.size()) / 100000.0;
    for (int i = 0; i < 100000; ++i) out.push_back(finite[static_cast<std::size_t>(i * stride)]);
    return out;
  }();
  return points;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr PclCloud() {
  static const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = [] {
    auto c = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (const Eigen::Vector3f& p : Points100k()) c->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    return c;
  }();
  return cloud;
}

void BM_KnnOutlierRemoval(benchmark::State& state) {
  const std::vector<Eigen::Vector3f>& points = Points100k();
  KnnOutlierOptions o;
  o.threads = static_cast<int>(state.range(0));
  KnnOutlierResult last;
  for (auto _ : state) {
    Result<KnnOutlierResult> r = RemoveKnnOutliers(points, o);
    last = std::move(r).value();
    benchmark::DoNotOptimize(last.kept.data());
  }
  state.counters["points"] = static_cast<double>(points.size());
  state.counters["kept"] = static_cast<double>(last.kept.size());
  state.counters["cells"] = static_cast<double>(last.cells);
  state.counters["own_cell"] = static_cast<double>(last.decided_own_cell);
  state.counters["full_scans"] = static_cast<double>(last.full_scans);
}
BENCHMARK(BM_KnnOutlierRemoval)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PclStatisticalOutlierRemoval(benchmark::State& state) {
  const auto cloud = PclCloud();
  std::size_t kept = 0;
  for (auto _ : state) {
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
    sor.setInputCloud(cloud);
    sor.setMeanK(10);
    sor.setStddevMulThresh(1.0);
    pcl::PointCloud<pcl::PointXYZ> out;
    sor.filter(out);
    kept = out.size();
    benchmark::DoNotOptimize(kept);
  }
  state.counters["kept"] = static_cast<double>(kept);
}
BENCHMARK(BM_PclStatisticalOutlierRemoval)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PclKdTreeFixedEpsilon(benchmark::State& state) {
  const auto cloud = PclCloud();
  std::vector<std::uint32_t> kept;
  for (auto _ : state) {
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(cloud);
    kept.clear();
    pcl::Indices idx;
    std::vector<float> d2;
    for (std::size_t i = 0; i < cloud->size(); ++i) {
      tree.nearestKSearch((*cloud)[i], 11, idx, d2);
      double sum = 0;
      int n = 0;
      for (std::size_t j = 0; j < idx.size() && n < 10; ++j) {
        if (static_cast<std::size_t>(idx[j]) == i) continue;
        sum += std::sqrt(static_cast<double>(d2[j]));
        ++n;
      }
      if (n > 0 && sum <= 0.005 * n) kept.push_back(static_cast<std::uint32_t>(i));
    }
    benchmark::DoNotOptimize(kept.data());
  }
  Result<KnnOutlierResult> ours = RemoveKnnOutliers(Points100k(), KnnOutlierOptions{});
  std::size_t same = 0;
  for (std::uint32_t i : kept) same += std::binary_search(ours->kept.begin(), ours->kept.end(), i);
  state.counters["kept"] = static_cast<double>(kept.size());
  state.counters["ours_kept"] = static_cast<double>(ours->kept.size());
  state.counters["same_as_ours"] = static_cast<double>(same);
}
BENCHMARK(BM_PclKdTreeFixedEpsilon)->Unit(benchmark::kMillisecond)->UseRealTime();

#ifdef GRASPD_CAPTURE_BENCH_FOX
struct Fox {
  CaptureInput input;
  CaptureResult result;  // from the frames, once
  std::unique_ptr<DepthGraspPlanner> planner = MakeAnalyticDepthPlanner();
};

const Fox& FoxCapture() {
  static const Fox* fox = [] {
    auto* f = new Fox;
    Result<testing::PhoneCapture> capture = testing::LoadFoxCapture();
    if (!capture.ok()) throw std::runtime_error(capture.error().ToString());
    f->input.camera = capture->camera;
    for (std::size_t i = 0; i < capture->frames.size(); i += 2) {
      f->input.frames.push_back(capture->frames[i]);
    }
    Result<CaptureResult> r = ReconstructCapture(f->input, CaptureOptions{}, f->planner.get());
    if (!r.ok()) throw std::runtime_error(r.error().ToString());
    f->result = std::move(r).value();
    return f;
  }();
  return *fox;
}

void ReportViews(benchmark::State& state, const CaptureResult& r) {
  for (const StageTiming& t : r.timings) state.counters[t.stage + "_ms"] = t.ms;
  state.counters["grasps"] = static_cast<double>(r.grasps_W.size());
  state.counters["object_points"] = static_cast<double>(r.object_W.size());
}

// One view's stages, the analytic planner: arg = view index (0 = top).
void BM_FoxViewStages(benchmark::State& state) {
  const Fox& fox = FoxCapture();
  const CaptureResult& r = fox.result;
  const std::size_t i = static_cast<std::size_t>(state.range(0));
  if (i >= r.views.size()) {
    state.SkipWithError("no such view");
    return;
  }
  const VirtualViewOptions options;
  VirtualDepthOptions render;
  render.background_W = r.ground_W;
  // The radii the pipeline chose are not returned; use the same rule here.
  const double radius = 0.5 * r.object_box_W.size_m.norm();
  const double distance = FitDistance(radius, options.intrinsics, options.distance_margin);
  const Eigen::Vector3d s = r.object_box_W.size_m;
  const double spacing = std::sqrt(2.0 * (s.x() * s.y() + s.y() * s.z() + s.z() * s.x()) /
                                   static_cast<double>(r.object_W.size()));
  const double spacing_px = spacing * options.intrinsics.fx_px / distance;
  render.splat_radius_px = std::clamp(static_cast<int>(std::lround(0.5 * spacing_px)), 0, 6);
  render.close_radius_px = std::clamp(static_cast<int>(std::ceil(spacing_px)), 1, 24);
  double render_ms = 0, inpaint_ms = 0, plan_ms = 0;
  std::size_t grasps = 0;
  for (auto _ : state) {
    auto t = std::chrono::steady_clock::now();
    RenderedDepth d =
        RenderVirtualDepth(r.object_W.points, r.views[i].X_WC, options.intrinsics, render);
    render_ms = MillisecondsSince(t);
    t = std::chrono::steady_clock::now();
    InpaintHoles(&d);
    inpaint_ms = MillisecondsSince(t);
    DepthPlanRequest request;
    request.depth = &d.depth;
    request.intrinsics = options.intrinsics;
    if (d.object_box) {  // as PlanMultiView: the object's pixels grown by 4 px, cropped to
      const ImageBox& b = *d.object_box;
      const int w = static_cast<int>(options.intrinsics.width_px);
      const int h = static_cast<int>(options.intrinsics.height_px);
      const int x0 = std::max(0, b.x - 4), y0 = std::max(0, b.y - 4);
      request.target_box = ImageBox{x0, y0, std::min(w, b.x + b.width + 4) - x0,
                                    std::min(h, b.y + b.height + 4) - y0};
      request.crop_to_target = true;
    }
    request.max_grasps = options.planner_candidates;
    t = std::chrono::steady_clock::now();
    Result<DepthPlanResult> planned = fox.planner->Plan(request);
    plan_ms = MillisecondsSince(t);
    grasps = planned.ok() ? planned->grasps_C.size() : 0;
  }
  state.SetLabel(r.views[i].view);
  state.counters["render_ms"] = render_ms;
  state.counters["inpaint_ms"] = inpaint_ms;
  state.counters["plan_ms"] = plan_ms;
  state.counters["candidates"] = static_cast<double>(grasps);
}
BENCHMARK(BM_FoxViewStages)->DenseRange(0, 8)->Unit(benchmark::kMillisecond)->UseRealTime();

// Cleaning, views and planning from the reconstructed fox cloud.
void BM_FoxFromCloud(benchmark::State& state) {
  const Fox& fox = FoxCapture();
  CaptureInput input = fox.input;
  PointCloud cloud;
  // The SfM cloud is not kept in the result: rebuild it once per process.
  static const PointCloud sparse = [&] {
    Result<SparseReconstruction> s = ReconstructSparse(fox.input.frames, fox.input.camera);
    if (!s.ok()) throw std::runtime_error(s.error().ToString());
    return s->points_W;
  }();
  input.cloud_W = sparse;
  CaptureResult last;
  for (auto _ : state) {
    Result<CaptureResult> r = ReconstructCapture(input, CaptureOptions{}, fox.planner.get());
    if (!r.ok()) throw std::runtime_error(r.error().ToString());
    last = std::move(r).value();
  }
  ReportViews(state, last);
  state.counters["sparse_points"] = static_cast<double>(last.sparse_points);
}
BENCHMARK(BM_FoxFromCloud)->Unit(benchmark::kMillisecond)->UseRealTime();

// Everything from the frames (structure from motion included).
void BM_FoxEndToEnd(benchmark::State& state) {
  const Fox& fox = FoxCapture();
  CaptureResult last;
  for (auto _ : state) {
    Result<CaptureResult> r = ReconstructCapture(fox.input, CaptureOptions{}, fox.planner.get());
    if (!r.ok()) throw std::runtime_error(r.error().ToString());
    last = std::move(r).value();
  }
  ReportViews(state, last);
  state.counters["frames"] = static_cast<double>(fox.input.frames.size());
}
BENCHMARK(BM_FoxEndToEnd)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

double ProcessCpuMs() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1e3 * static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-3 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// All 50 fox frames, decoded once per process (LoadFoxCapture); the load's wall and process CPU.
struct FoxFrames {
  testing::PhoneCapture capture;
  double load_wall_ms = 0;
  double load_cpu_ms = 0;
};

const FoxFrames& FoxAllFrames() {
  static const FoxFrames* fox = [] {
    auto* f = new FoxFrames;
    const double cpu = ProcessCpuMs();
    const auto start = std::chrono::steady_clock::now();
    Result<testing::PhoneCapture> capture = testing::LoadFoxCapture();
    if (!capture.ok()) throw std::runtime_error(capture.error().ToString());
    f->load_wall_ms = MillisecondsSince(start);
    f->load_cpu_ms = ProcessCpuMs() - cpu;
    f->capture = std::move(capture).value();
    return f;
  }();
  return *fox;
}

// ReconstructSparse (default options) on all 50 fox frames, one call per iteration (run with
// --benchmark_repetitions for medians). Counters: the last call's stage timings (wall), its
// process CPU (every thread, getrusage), the result (points, frames used, mean reprojection
// error, points seen in 3+ frames, the fraction within the cameras' median distance of the
// point their optical axes converge on) and the one load (not timed per call).
void BM_SparseReconstructionFox(benchmark::State& state) {
  const FoxFrames& fox = FoxAllFrames();
  const std::vector<CaptureFrame>& frames = fox.capture.frames;
  SparseReconstruction last;
  double cpu_ms = 0;
  for (auto _ : state) {
    const double cpu = ProcessCpuMs();
    Result<SparseReconstruction> r = ReconstructSparse(frames, fox.capture.camera);
    cpu_ms = ProcessCpuMs() - cpu;
    if (!r.ok()) {
      state.SkipWithError(r.error().ToString().c_str());
      return;
    }
    last = std::move(r).value();
  }
  for (const StageTiming& t : last.timings) state.counters[t.stage + "_ms"] = t.ms;
  state.counters["process_cpu_ms"] = cpu_ms;
  const std::size_t n = last.points_W.size();
  double reprojection = 0;
  std::size_t long_tracks = 0;
  for (std::size_t i = 0; i < n; ++i) {
    reprojection += last.reprojection_error_px[i];
    if (last.track_length[i] >= 3) ++long_tracks;
  }
  std::vector<Pose> X_WC;
  for (const CaptureFrame& frame : frames) X_WC.push_back(frame.X_WC);
  const std::optional<Eigen::Vector3d> focus = ConvergencePoint(X_WC);
  if (focus && n > 0) {
    std::vector<double> camera_distances;
    for (const Pose& X : X_WC) camera_distances.push_back((X.translation() - *focus).norm());
    std::sort(camera_distances.begin(), camera_distances.end());
    const double median_distance = camera_distances[camera_distances.size() / 2];
    std::size_t near = 0;
    for (const Eigen::Vector3f& p : last.points_W.points) {
      near += (p.cast<double>() - *focus).norm() < median_distance;
    }
    state.counters["near_fraction"] = static_cast<double>(near) / static_cast<double>(n);
  }
  state.counters["frames"] = static_cast<double>(frames.size());
  state.counters["frames_used"] = static_cast<double>(last.frames_used);
  state.counters["points"] = static_cast<double>(n);
  state.counters["tracks_3plus"] = static_cast<double>(long_tracks);
  state.counters["mean_reprojection_px"] = n > 0 ? reprojection / static_cast<double>(n) : 0.0;
  state.counters["load_wall_ms"] = fox.load_wall_ms;
  state.counters["load_cpu_ms"] = fox.load_cpu_ms;
}
BENCHMARK(BM_SparseReconstructionFox)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
#endif

}  // namespace
}  // namespace graspd

BENCHMARK_MAIN();

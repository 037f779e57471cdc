// Pipeline E per-frame cost: DemonstrationAnalyzer::AddFrame on two airplane
// parts (fuselage + a wheel or an aileron, each sampled to 10k points) in
// contact, with 3 fingertips near the small part, against a brute-force
// baseline in the same run. Counters: median_ms / p90_ms per frame, contact
// and grasp points per frame; the baseline adds ratio_vs_kdtree and a
// cross-check of its contact points against the analyzer's.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <benchmark/benchmark.h>

#include "core/markers/aruco_marker_tracker.h"
#include "core/mesh/surface_sampler.h"
#include "core/mesh/triangle_mesh.h"
#include "core/pipelines/demonstration/demonstration_analyzer.h"
#include "tests/server/demonstration/marker_scene.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

constexpr int kFrames = 60;
constexpr std::uint32_t kPointsPerPart = 10000;
constexpr double kGraspRadius = 0.01, kContactRadius = 0.005;

using ::graspd::testing::DataDir;

SurfaceSamples SamplePart(const std::string& name) {
  const auto path = DataDir() / "meshes/airplane_assembly/mini_fixedwing_02" / (name + ".stl");
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  Result<TriangleMesh> mesh = ReadMesh(bytes.str(), MeshFormat::kStl, path.string());
  if (!mesh.ok()) throw std::runtime_error(mesh.error().ToString());
  SurfaceSamplingOptions options;
  options.num_points = kPointsPerPart;
  options.seed = 1;
  Result<SurfaceSamples> samples = SampleSurface(*mesh, options);
  if (!samples.ok()) throw std::runtime_error(samples.error().ToString());
  return std::move(samples).value();
}

struct Frame {
  double t_s = 0;
  std::vector<std::optional<Pose>> X_CP;  // fuselage, small part
  std::vector<Eigen::Vector3d> p_CF;      // thumb, index, middle
};

// The STLs share the assembled model frame, so identity relative poses put the
// parts in contact; the small part then slides +-1.5 mm along the fuselage x
// while the whole assembly turns in front of the camera.
struct Scene {
  SurfaceSamples fuselage, part;
  std::vector<Frame> frames;
};

Scene MakeScene(const std::string& part_name) {
  Scene s{SamplePart("fuselage"), SamplePart(part_name), {}};
  for (int k = 0; k < kFrames; ++k) {
    Pose X_CF = Pose::Identity();
    X_CF.linear() =
        Eigen::AngleAxisd(0.4 + 0.01 * k, Eigen::Vector3d(0.2, 1.0, 0.3).normalized()).matrix();
    X_CF.translation() = Eigen::Vector3d(0.02 * std::sin(0.1 * k), -0.05, 0.6);
    Pose X_FP = Pose::Identity();
    X_FP.translation().x() = 0.0015 * std::sin(0.3 * k);
    const Pose X_CP = X_CF * X_FP;
    Frame f{k / 30.0, {X_CF, X_CP}, {}};
    for (std::size_t finger = 0; finger < 3; ++finger) {
      const std::size_t i = (finger * 3331 + 17 * k) % s.part.points.size();
      const Eigen::Vector3d p_PT = (s.part.points[i] + 0.004f * s.part.normals[i]).cast<double>();
      f.p_CF.push_back(X_CP * p_PT);
    }
    s.frames.push_back(std::move(f));
  }
  return s;
}

const Scene& SceneFor(const std::string& part_name) {
  static std::map<std::string, Scene> scenes;
  auto it = scenes.find(part_name);
  if (it == scenes.end()) it = scenes.emplace(part_name, MakeScene(part_name)).first;
  return it->second;
}

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

std::map<std::string, double>& KdTreeMedianMs() {
  static std::map<std::string, double> medians;
  return medians;
}
std::map<std::string, std::vector<std::uint32_t>>& KdTreeContactsPerFrame() {
  static std::map<std::string, std::vector<std::uint32_t>> contacts;
  return contacts;
}

const char* const kParts[] = {"wheel_left", "aileron_left"};

// The fuselage and `part_name`, three fingers, the benchmark's radii.
DemonstrationAnalyzer MakeAnalyzer(const Scene& scene, const std::string& part_name) {
  auto created = DemonstrationAnalyzer::Create(
      {{"fuselage", scene.fuselage.points, scene.fuselage.surface_area_m2},
       {part_name, scene.part.points, scene.part.surface_area_m2}},
      {"thumb", "index", "middle"}, {kGraspRadius, kContactRadius, false});
  if (!created.ok()) throw std::runtime_error(created.error().ToString());
  return std::move(created).value();
}

void BM_AnalyzerFrame(benchmark::State& state) {
  const std::string name = kParts[state.range(0)];
  const Scene& scene = SceneFor(name);
  DemonstrationAnalyzer analyzer = MakeAnalyzer(scene, name);
  std::vector<double> ms;
  std::vector<std::uint32_t> contacts(kFrames, 0);
  double grasp_points = 0, contact_points = 0;
  std::size_t k = 0;
  double t_offset = 0;
  for (auto _ : state) {
    const Frame& f = scene.frames[k % kFrames];
    const auto start = std::chrono::steady_clock::now();
    Result<FrameReport> report = analyzer.AddFrame(f.t_s + t_offset, f.X_CP, f.p_CF);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
    if (!report.ok()) throw std::runtime_error(report.error().ToString());
    grasp_points += report->parts[1].grasp_points;
    contact_points += report->parts[0].contact_points + report->parts[1].contact_points;
    contacts[k % kFrames] = report->parts[0].contact_points + report->parts[1].contact_points;
    if (++k % kFrames == 0) t_offset += kFrames;
  }
  const double n = static_cast<double>(ms.size());
  state.counters["median_ms"] = Percentile(ms, 0.5);
  state.counters["p90_ms"] = Percentile(ms, 0.9);
  state.counters["grasp_points_per_frame"] = grasp_points / n;
  state.counters["contact_points_per_frame"] = contact_points / n;
  KdTreeMedianMs()[name] = Percentile(ms, 0.5);
  KdTreeContactsPerFrame()[name] = contacts;
}

// Every point against every point: the fingertips against each part, and each
// part's points against the other's (stopping at the first hit).
std::uint32_t BruteForceFrame(const Scene& scene, const Frame& f, std::vector<float>& grasp) {
  const std::vector<Eigen::Vector3f>* points[2] = {&scene.fuselage.points, &scene.part.points};
  const float rg2 = static_cast<float>(kGraspRadius * kGraspRadius);
  for (int p = 0; p < 2; ++p) {
    const Pose X_PC = f.X_CP[p]->inverse();
    for (const Eigen::Vector3d& tip : f.p_CF) {
      const Eigen::Vector3f q = (X_PC * tip).cast<float>();
      for (std::size_t i = 0; i < points[p]->size(); ++i) {
        if (((*points[p])[i] - q).squaredNorm() <= rg2) grasp[i] += 1.0f;
      }
    }
  }
  std::uint32_t contacts = 0;
  const float rc2 = static_cast<float>(kContactRadius * kContactRadius);
  for (int a = 0; a < 2; ++a) {
    const int b = 1 - a;
    const Eigen::Isometry3f X_AB = (f.X_CP[a]->inverse() * *f.X_CP[b]).cast<float>();
    std::vector<Eigen::Vector3f> b_in_a(points[b]->size());
    for (std::size_t j = 0; j < b_in_a.size(); ++j) b_in_a[j] = X_AB * (*points[b])[j];
    for (const Eigen::Vector3f& p : *points[a]) {
      for (const Eigen::Vector3f& q : b_in_a) {
        if ((p - q).squaredNorm() <= rc2) {
          ++contacts;
          break;
        }
      }
    }
  }
  return contacts;
}

void BM_BruteForceFrame(benchmark::State& state) {
  const std::string name = kParts[state.range(0)];
  const Scene& scene = SceneFor(name);
  std::vector<float> grasp(kPointsPerPart, 0.0f);
  std::vector<double> ms;
  double mismatched = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t frame = k++ % kFrames;
    const auto start = std::chrono::steady_clock::now();
    const std::uint32_t contacts = BruteForceFrame(scene, scene.frames[frame], grasp);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
    const auto& fast = KdTreeContactsPerFrame()[name];
    if (!fast.empty()) mismatched += std::abs(static_cast<double>(contacts) - fast[frame]);
  }
  benchmark::DoNotOptimize(grasp.data());
  state.counters["median_ms"] = Percentile(ms, 0.5);
  state.counters["contact_points_mismatched"] = mismatched / static_cast<double>(ms.size());
  if (const auto it = KdTreeMedianMs().find(name); it != KdTreeMedianMs().end()) {
    state.counters["ratio_vs_kdtree"] = Percentile(ms, 0.5) / it->second;
  }
}

// The whole per-frame work of a marker-driven session at 640x480, as the
// server does it: decode the PNG, detect the three markers (two parts and the
// glove) and estimate their poses, compose X_CP = X_CM X_MP, then AddFrame.
// Frames are rendered beforehand from the same scene (markers rigidly on the
// parts), so the poses the tracker recovers drive the analyzer.
void BM_FullFrame(benchmark::State& state) {
  const std::string name = kParts[state.range(0)];
  const Scene& scene = SceneFor(name);
  testing::SyntheticCamera camera;
  const auto facing = [](double x, double y) {
    Pose X;  // marker z towards the camera
    X.linear() = Eigen::AngleAxisd(3.14159265358979, Eigen::Vector3d::UnitX()).matrix();
    X.translation() = Eigen::Vector3d(x, y, 0.6);
    return X;
  };
  // Marker-to-part transforms chosen so the markers face the camera at frame 0.
  const Pose X_PM[2] = {scene.frames[0].X_CP[0]->inverse() * facing(-0.09, -0.05),
                        scene.frames[0].X_CP[1]->inverse() * facing(0.09, -0.05)};
  const Pose X_CGlove = facing(0.0, 0.09);
  std::vector<std::string> pngs;
  for (const Frame& f : scene.frames) {
    pngs.push_back(testing::RenderMarkersPng(
        camera,
        {{1, 0.05, *f.X_CP[0] * X_PM[0]}, {2, 0.05, *f.X_CP[1] * X_PM[1]}, {3, 0.05, X_CGlove}}));
  }
  CameraModel model{640, 480, camera.fx_px, camera.fy_px, camera.cx_px, camera.cy_px, {}};
  auto tracker =
      ArucoMarkerTracker::Create(model, "DICT_6X6_250", {{1, 0.05}, {2, 0.05}, {3, 0.05}});
  if (!tracker.ok()) throw std::runtime_error(tracker.error().ToString());
  DemonstrationAnalyzer analyzer = MakeAnalyzer(scene, name);
  std::vector<double> ms;
  double seen = 0;
  std::size_t k = 0;
  double t_offset = 0;
  for (auto _ : state) {
    const std::size_t i = k % kFrames;
    const auto start = std::chrono::steady_clock::now();
    Result<GrayImage> image = DecodeGrayImage(pngs[i], "frame.image");
    if (!image.ok()) throw std::runtime_error(image.error().ToString());
    Result<std::vector<MarkerObservation>> markers = tracker->Detect(*image);
    if (!markers.ok()) throw std::runtime_error(markers.error().ToString());
    std::vector<std::optional<Pose>> X_CP(2);
    for (const MarkerObservation& m : *markers) {
      if (m.id == 1 || m.id == 2) X_CP[m.id - 1] = m.X_CM * X_PM[m.id - 1].inverse();
    }
    Result<FrameReport> report =
        analyzer.AddFrame(scene.frames[i].t_s + t_offset, X_CP, scene.frames[i].p_CF);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
    if (!report.ok()) throw std::runtime_error(report.error().ToString());
    seen += static_cast<double>(markers->size());
    if (++k % kFrames == 0) t_offset += kFrames;
  }
  state.counters["median_ms"] = Percentile(ms, 0.5);
  state.counters["p90_ms"] = Percentile(ms, 0.9);
  state.counters["markers_per_frame"] = seen / static_cast<double>(ms.size());
}

BENCHMARK(BM_FullFrame)->Arg(0)->Arg(1)->ArgName("part")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AnalyzerFrame)->Arg(0)->Arg(1)->ArgName("part")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BruteForceFrame)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("part")
    ->Iterations(8)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace graspd

BENCHMARK_MAIN();

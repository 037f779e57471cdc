// The simulated depth camera (sim/render/depth_renderer.h): one 640x480 frame of a pile of 5 YCB
// objects (visual meshes, ~15.7k triangles each) on a 1x1 m table, seen from 0.65 m at 30 degrees
// from vertical, with the structured-light sensor model on (incidence, projector shadow rays,
// axial noise, disparity quantization). Arg = render threads. Counters: returns (fraction of
// pixels with a depth) and object_pixels (fraction whose ideal ray hits an object).
// BM_MovePosesAndRender also moves every body before each frame (the instance-transform update
// and top-level rebuild a physics step costs). Issue target: <= 20 ms per frame on 2 cores.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/mesh/triangle_mesh.h"
#include "sim/render/depth_renderer.h"
#include "tests/support/test_data.h"

namespace graspd::sim {
namespace {

using ::graspd::testing::DataDir;

TriangleMesh LoadYcb(const std::string& name) {
  const std::filesystem::path path =
      DataDir() / "meshes" / "ycb" / name / "textured_simple_reoriented.obj";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream bytes;
  bytes << in.rdbuf();
  Result<TriangleMesh> mesh = ReadMesh(bytes.str(), MeshFormat::kObj, path.string());
  if (!mesh.ok()) throw std::runtime_error(mesh.error().ToString());
  return std::move(mesh).value();
}

struct PileObject {
  const char* name;
  double x_m, y_m, yaw_deg, lift_m;  // bbox centre on the table, yaw about z_W, height of its base
  Eigen::Vector3f rgb;
};

// Close together around the origin, the banana resting across the soup can.
constexpr double kTableHalf_m = 0.5;
const PileObject kPile[] = {
    {"YcbCrackerBox", -0.09, 0.04, 20.0, 0.0, {0.8f, 0.2f, 0.1f}},
    {"YcbTomatoSoupCan", 0.04, 0.07, 0.0, 0.0, {0.7f, 0.1f, 0.1f}},
    {"YcbMustardBottle", 0.08, -0.06, -35.0, 0.0, {0.9f, 0.8f, 0.1f}},
    {"YcbBanana", 0.05, 0.06, 60.0, 0.102, {0.9f, 0.9f, 0.3f}},
    {"YcbPowerDrill", -0.03, -0.09, 110.0, 0.0, {0.2f, 0.3f, 0.6f}},
};

struct PileScene {
  DepthRenderer renderer;
  std::vector<Eigen::Isometry3d> X_WB;  // rest poses, one per object (table excluded)
  PinholeCamera camera;
  Eigen::Isometry3d X_WC;

  PileScene() {
    RenderMesh table;
    const float h = static_cast<float>(kTableHalf_m);
    table.mesh.vertices = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
    table.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    table.flat_rgb = {0.55f, 0.45f, 0.35f};
    renderer.AddBody(std::move(table));
    for (const PileObject& object : kPile) {
      RenderMesh visual;
      visual.mesh = LoadYcb(object.name);
      visual.flat_rgb = object.rgb;
      Eigen::AlignedBox3f box;
      for (const Eigen::Vector3f& p : visual.mesh.vertices) box.extend(p);
      const Eigen::Vector3d centre_B = box.center().cast<double>();
      // Rotate about the bbox centre, then put the bbox bottom at lift_m above the table.
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = Eigen::AngleAxisd(object.yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ())
                       .toRotationMatrix();
      X.translation() =
          Eigen::Vector3d(object.x_m, object.y_m, object.lift_m + (centre_B.z() - box.min().z())) -
          X.linear() * centre_B;
      const int id = renderer.AddBody(std::move(visual));
      renderer.SetPose(id, X);
      X_WB.push_back(X);
    }
    const double tilt = 30.0 * M_PI / 180.0;
    X_WC = LookAt(0.65 * Eigen::Vector3d(0.0, -std::sin(tilt), std::cos(tilt)),
                  Eigen::Vector3d::Zero());
  }
};

PileScene& Scene() {
  static PileScene scene;
  return scene;
}

void ReportCounters(benchmark::State& state, const RenderedFrame& frame) {
  const double pixels = static_cast<double>(frame.depth_m.size());
  double returns = 0, objects = 0;
  for (std::size_t i = 0; i < frame.depth_m.size(); ++i) {
    returns += !std::isnan(frame.depth_m[i]);
    objects += frame.body_id[i] > 0;
  }
  state.counters["returns"] = returns / pixels;
  state.counters["object_pixels"] = objects / pixels;
}

void BM_RenderPile(benchmark::State& state) {
  PileScene& s = Scene();
  const SensorNoiseModel noise;
  const int threads = static_cast<int>(state.range(0));
  std::uint64_t seed = 0;
  RenderedFrame frame;
  for (auto _ : state) {
    frame = s.renderer.Render(s.camera, s.X_WC, noise, ++seed, threads);
    benchmark::DoNotOptimize(frame.depth_m.data());
  }
  ReportCounters(state, frame);
}
BENCHMARK(BM_RenderPile)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(5);

void BM_MovePosesAndRender(benchmark::State& state) {
  PileScene& s = Scene();
  const SensorNoiseModel noise;
  const int threads = static_cast<int>(state.range(0));
  std::uint64_t seed = 0;
  RenderedFrame frame;
  for (auto _ : state) {
    ++seed;
    for (std::size_t i = 0; i < s.X_WB.size(); ++i) {
      const double wobble_m = 1e-3 * static_cast<double>(seed % 3);
      s.renderer.SetPose(static_cast<int>(i) + 1,
                         Eigen::Translation3d(wobble_m, 0.0, 0.0) * s.X_WB[i]);
    }
    frame = s.renderer.Render(s.camera, s.X_WC, noise, seed, threads);
    benchmark::DoNotOptimize(frame.depth_m.data());
  }
  ReportCounters(state, frame);
}
BENCHMARK(BM_MovePosesAndRender)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(5);

}  // namespace
}  // namespace graspd::sim

BENCHMARK_MAIN();

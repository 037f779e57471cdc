// Pipeline B's antipodal grasp sampler on the GPD tutorial clouds (one core):
// krylon.pcd (4,467 points, a complete spray-can model) at several sample
// counts, and the mug of table_mug.pcd (segmented beforehand, untimed) with
// the whole 104k-point scene as obstacles and the table as support. Counters:
// candidates (hands scored), grasps, and the stage times of the last run.
// Baseline in the same run: PCL's NormalEstimation (radius 1 cm) on the same
// downsampled krylon points, against the sampler's own normals stage
// (BM_SamplerNormalsKrylon). And object segmentation's normals (cylinder,
// region growing) before and after issue 22: PCL's NormalEstimation with
// curvature (BM_PclSegmentationNormalsMug, the old wrapper's calls) against
// core/mesh's EstimateNormalsAndCurvature (BM_OwnSegmentationNormalsMug) on the
// table_mug scan at the segmentation defaults (4 mm voxels, 2 cm radius),
// both single-threaded, tree builds included; the latter's counters compare
// its output with PCL's (points with a normal, angles, curvature).
#include <benchmark/benchmark.h>
#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "core/antipodal/antipodal_grasp_sampler.h"
#include "core/io/cloud_file.h"
#include "core/mesh/surface_normals.h"
#include "core/segmentation/voxel_downsampler.h"
#include "tests/core/antipodal/real_scenes.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using ::graspd::testing::DataDir;

PointCloud Load(const std::string& relative) {
  const std::string path = (DataDir() / relative).string();
  Result<std::string> bytes = ReadFileToString(path);
  if (!bytes.ok()) throw std::runtime_error(bytes.error().ToString());
  Result<CloudFileFormat> format = CloudFormatFromPath(path);
  if (!format.ok()) throw std::runtime_error(format.error().ToString());
  Result<PointCloud> cloud = ReadCloudFile(*bytes, *format, path);
  if (!cloud.ok()) throw std::runtime_error(cloud.error().ToString());
  return std::move(cloud).value();
}

const PointCloud& Krylon() {
  static const PointCloud cloud = Load("clouds/gpd/krylon.pcd");
  return cloud;
}

struct MugScene {
  PointCloud scene;
  testing::TabletopObject mug;
};

const MugScene& Mug() {
  static const MugScene s = [] {
    MugScene m;
    m.scene = Load("clouds/gpd/table_mug.pcd");
    m.mug = testing::SegmentTabletopObject(m.scene, Eigen::Vector3d::Zero());
    if (!m.mug.found) throw std::runtime_error("no mug above the table");
    return m;
  }();
  return s;
}

void Report(benchmark::State& state, const AntipodalResult& r) {
  state.counters["candidates"] = static_cast<double>(r.candidates);
  state.counters["grasps"] = static_cast<double>(r.grasps.size());
  for (const StageTiming& t : r.timings) state.counters[t.stage + "_ms"] = t.ms;
}

void BM_AntipodalKrylon(benchmark::State& state) {
  AntipodalRequest request;
  request.object = &Krylon();
  AntipodalSamplerConfig config;
  config.num_samples = static_cast<int>(state.range(0));
  AntipodalResult last;
  for (auto _ : state) {
    Result<AntipodalResult> r = SampleAntipodalGrasps(request, config);
    if (!r.ok()) {
      state.SkipWithError(r.error().ToString().c_str());
      return;
    }
    last = std::move(r).value();
    benchmark::DoNotOptimize(last.grasps.data());
  }
  Report(state, last);
}
BENCHMARK(BM_AntipodalKrylon)->Arg(5)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_AntipodalMug(benchmark::State& state) {
  const MugScene& m = Mug();
  AntipodalRequest request;
  request.object = &m.mug.object;
  request.scene = &m.scene;
  request.support_plane_F = m.mug.table;
  AntipodalSamplerConfig config;
  config.num_samples = static_cast<int>(state.range(0));
  AntipodalResult last;
  for (auto _ : state) {
    Result<AntipodalResult> r = SampleAntipodalGrasps(request, config);
    if (!r.ok()) {
      state.SkipWithError(r.error().ToString().c_str());
      return;
    }
    last = std::move(r).value();
    benchmark::DoNotOptimize(last.grasps.data());
  }
  Report(state, last);
  state.counters["object_points"] = static_cast<double>(m.mug.object.size());
}
BENCHMARK(BM_AntipodalMug)->Arg(200)->Unit(benchmark::kMillisecond);

std::vector<Eigen::Vector3f> KrylonVoxels() {
  SampledPoints finite;
  const PointCloud& c = Krylon();
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (IsFinite(c.points[i])) finite.push_back(c.points[i], static_cast<std::uint32_t>(i));
  }
  return VoxelDownsample(finite, 0.003f).points.points;
}

// The baseline: the textbook PCL normals on the same points and radius.
void BM_PclNormalsKrylon(benchmark::State& state) {
  const std::vector<Eigen::Vector3f> pts = KrylonVoxels();
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : pts) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  for (auto _ : state) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
    estimation.setInputCloud(cloud);
    estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
    estimation.setRadiusSearch(0.01);
    pcl::PointCloud<pcl::Normal> normals;
    estimation.compute(normals);
    benchmark::DoNotOptimize(normals.data());
  }
  state.counters["points"] = static_cast<double>(pts.size());
}
BENCHMARK(BM_PclNormalsKrylon)->Unit(benchmark::kMillisecond);

// The sampler's normals stage (tree build included, as PCL's includes its own).
void BM_SamplerNormalsKrylon(benchmark::State& state) {
  const std::vector<Eigen::Vector3f> pts = KrylonVoxels();
  for (auto _ : state) {
    const PointKdTree tree(pts);
    auto normals = EstimateSurfaceNormals(tree, pts, 0.01, {Eigen::Vector3f::Zero(), true});
    benchmark::DoNotOptimize(normals.data());
  }
  state.counters["points"] = static_cast<double>(pts.size());
}
BENCHMARK(BM_SamplerNormalsKrylon)->Unit(benchmark::kMillisecond);

// Object segmentation's normals: the table_mug scan, sensor at the origin.
constexpr double kSegmentationRadiusM = 0.02;

const std::vector<Eigen::Vector3f>& MugScanVoxels() {
  static const std::vector<Eigen::Vector3f> pts = [] {
    SampledPoints finite;
    const PointCloud& c = Mug().scene;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (IsFinite(c.points[i])) finite.push_back(c.points[i], static_cast<std::uint32_t>(i));
    }
    return VoxelDownsample(finite, 0.004f).points.points;
  }();
  return pts;
}

pcl::PointCloud<pcl::Normal> PclNormals(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud) {
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(cloud);
  estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  estimation.setRadiusSearch(kSegmentationRadiusM);
  estimation.setViewPoint(0, 0, 0);
  pcl::PointCloud<pcl::Normal> normals;
  estimation.compute(normals);
  return normals;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr ToPcl(const std::vector<Eigen::Vector3f>& pts) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : pts) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return cloud;
}

void BM_PclSegmentationNormalsMug(benchmark::State& state) {
  const std::vector<Eigen::Vector3f>& pts = MugScanVoxels();
  for (auto _ : state) {
    // The old wrapper copied the points into a PCL cloud on every call.
    const pcl::PointCloud<pcl::Normal> normals = PclNormals(ToPcl(pts));
    benchmark::DoNotOptimize(normals.data());
  }
  state.counters["points"] = static_cast<double>(pts.size());
}
BENCHMARK(BM_PclSegmentationNormalsMug)->Unit(benchmark::kMillisecond);

void BM_OwnSegmentationNormalsMug(benchmark::State& state) {
  const std::vector<Eigen::Vector3f>& pts = MugScanVoxels();
  NormalsAndCurvature ours;
  for (auto _ : state) {
    const PointKdTree tree(pts);
    ours = EstimateNormalsAndCurvature(tree, pts, kSegmentationRadiusM, {});
    benchmark::DoNotOptimize(ours.normals.data());
  }
  // Outputs against PCL's (untimed).
  const pcl::PointCloud<pcl::Normal> theirs = PclNormals(ToPcl(pts));
  std::vector<double> angles, curvature;
  double presence_differs = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3f t = theirs[i].getNormalVector3fMap();
    const bool has_theirs = t.allFinite(), has_ours = HasNormal(ours.normals[i]);
    presence_differs += has_theirs != has_ours;
    if (!has_theirs || !has_ours) continue;
    const double cos = std::clamp<double>(ours.normals[i].dot(t), -1.0, 1.0);
    angles.push_back(std::acos(cos) * 180.0 / 3.14159265358979);
    curvature.push_back(std::abs(ours.curvature[i] - theirs[i].curvature));
  }
  std::sort(angles.begin(), angles.end());
  std::sort(curvature.begin(), curvature.end());
  state.counters["points"] = static_cast<double>(pts.size());
  state.counters["presence_differs"] = presence_differs;
  if (!angles.empty()) {
    state.counters["angle_deg_p50"] = angles[angles.size() / 2];
    state.counters["angle_deg_max"] = angles.back();
    state.counters["curv_diff_p50"] = curvature[curvature.size() / 2];
    state.counters["curv_diff_max"] = curvature.back();
  }
}
BENCHMARK(BM_OwnSegmentationNormalsMug)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace graspd

BENCHMARK_MAIN();

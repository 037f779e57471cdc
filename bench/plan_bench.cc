// Pipeline A on real clouds: graspd's TabletopPlanner against the textbook
// PCL pipeline (voxel 5 mm → SACSegmentation plane 1 cm → EuclideanClusterExtraction
// 2 cm → PCA per cluster) on the same points, in the same process.
// Run through bench/run_plan_bench.sh, which pins one core, repeats 20 times
// and reports medians and ratios.

#include <benchmark/benchmark.h>

#include <pcl/common/centroid.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Eigenvalues>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "core/io/cloud_file.h"
#include "core/pipelines/tabletop/tabletop_pipeline.h"

namespace graspd {
namespace {

struct Scene {
  const char* name;
  const char* path;
  double max_z_m;  // workspace: nearer than this (the table region)
};

const Scene kScenes[] = {
    {"stereo_mug_640x480", "clouds/pcl/table_scene_mug_stereo_textured.pcd", 10.0},
    {"stereo_mug_640x480_roi", "clouds/pcl/table_scene_mug_stereo_textured.pcd", 1.5},
    {"grabber_640x480", "clouds/pcl/grabber_sequences/frame_20121214T142255.814212.pcd", 10.0},
    {"gpd_table_mug", "clouds/gpd/table_mug.pcd", 10.0},
};

std::filesystem::path DataDir() {
  if (const char* env = std::getenv("GRASP_DATA_DIR"); env && env[0]) return env;
  return std::filesystem::path(GRASPD_SOURCE_DIR) / ".." / "shared" / "data";
}

const PointCloud& Load(const Scene& s) {
  static std::map<std::string, PointCloud> cache;
  auto it = cache.find(s.name);
  if (it != cache.end()) return it->second;
  const std::string path = (DataDir() / s.path).string();
  auto bytes = ReadFileToString(path);
  if (!bytes.ok()) {
    std::fprintf(stderr, "cannot read %s: %s\n", path.c_str(), bytes.error().ToString().c_str());
    std::exit(1);
  }
  auto cloud = ReadPcd(*bytes, path);
  if (!cloud.ok()) {
    std::fprintf(stderr, "cannot parse %s: %s\n", path.c_str(), cloud.error().ToString().c_str());
    std::exit(1);
  }
  return cache.emplace(s.name, std::move(cloud).value()).first->second;
}

AxisAlignedBox Workspace(const Scene& s) {
  AxisAlignedBox b;
  b.max_m.z() = s.max_z_m;
  return b;
}

void BM_GraspdPlan(benchmark::State& state, const Scene* scene) {
  const PointCloud& cloud = Load(*scene);
  const TabletopPlanner planner;
  TabletopRequest req;
  req.workspace = Workspace(*scene);
  std::map<std::string, double> stage_ms;
  std::size_t objects = 0, grasps = 0;
  for (auto _ : state) {
    auto r = planner.Plan(cloud, req);
    if (!r.ok()) {
      state.SkipWithError(r.error().ToString().c_str());
      return;
    }
    for (const auto& t : r->timings) stage_ms[t.stage] += t.ms;
    objects = r->objects.size();
    grasps = r->grasps.size();
    benchmark::DoNotOptimize(r);
  }
  for (const auto& [stage, ms] : stage_ms) {
    state.counters[stage + "_ms"] = ms / static_cast<double>(state.iterations());
  }
  state.counters["objects"] = static_cast<double>(objects);
  state.counters["grasps"] = static_cast<double>(grasps);
}

void BM_PclTextbook(benchmark::State& state, const Scene* scene) {
  const PointCloud& cloud = Load(*scene);
  const AxisAlignedBox ws = Workspace(*scene);
  std::size_t objects = 0;
  for (auto _ : state) {
    // Conversion and crop are the same O(N) pass graspd does in its "crop" stage.
    auto in = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    in->reserve(cloud.size());
    for (const auto& p : cloud.points) {
      if (IsFinite(p) && ws.Contains(p)) in->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    }
    auto voxels = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    pcl::VoxelGrid<pcl::PointXYZ> vg;
    vg.setInputCloud(in);
    vg.setLeafSize(0.005f, 0.005f, 0.005f);
    vg.filter(*voxels);

    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setMaxIterations(1000);
    seg.setDistanceThreshold(0.01);
    seg.setInputCloud(voxels);
    auto inliers = pcl::make_shared<pcl::PointIndices>();
    pcl::ModelCoefficients coeffs;
    seg.segment(*inliers, coeffs);

    auto rest = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    pcl::ExtractIndices<pcl::PointXYZ> extract;
    extract.setInputCloud(voxels);
    extract.setIndices(inliers);
    extract.setNegative(true);
    extract.filter(*rest);

    auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
    tree->setInputCloud(rest);
    std::vector<pcl::PointIndices> clusters;
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(0.02);
    ec.setMinClusterSize(40);
    ec.setMaxClusterSize(200000);
    ec.setSearchMethod(tree);
    ec.setInputCloud(rest);
    ec.extract(clusters);

    for (const auto& c : clusters) {
      Eigen::Vector4f centroid = Eigen::Vector4f::Zero();
      Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
      pcl::computeMeanAndCovarianceMatrix(*rest, c, cov, centroid);
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eig(cov);
      benchmark::DoNotOptimize(eig.eigenvectors());
    }
    objects = clusters.size();
  }
  state.counters["clusters"] = static_cast<double>(objects);
}

// Decoding cost of the input itself (binary_compressed / ascii PCD).
void BM_ReadPcd(benchmark::State& state, const Scene* scene) {
  auto bytes = ReadFileToString((DataDir() / scene->path).string());
  if (!bytes.ok()) {
    state.SkipWithError(bytes.error().ToString().c_str());
    return;
  }
  for (auto _ : state) {
    auto cloud = ReadPcd(*bytes);
    benchmark::DoNotOptimize(cloud);
  }
}

int RegisterAll() {
  for (const Scene& s : kScenes) {
    benchmark::RegisterBenchmark((std::string("GraspdPlan/") + s.name).c_str(), BM_GraspdPlan, &s)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("PclTextbook/") + s.name).c_str(), BM_PclTextbook, &s)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("ReadPcd/") + s.name).c_str(), BM_ReadPcd, &s)
        ->Unit(benchmark::kMillisecond);
  }
  return 0;
}
const int kRegistered = RegisterAll();

}  // namespace
}  // namespace graspd

BENCHMARK_MAIN();

// Pipeline A on real clouds: graspd's TabletopPlanner against two PCL pipelines on the same points,
// in the same process:
//  (a) PclTextbook: what a user would write first (voxel 5 mm → SACSegmentation plane 1 cm →
//      ExtractIndices → EuclideanClusterExtraction 2 cm over every non-plane point → PCA per
//      cluster);
//  (b) PclLikeForLike: graspd's algorithm with PCL's parts — the same crop, voxel size, RANSAC
//      budget (TabletopPlannerConfig::plane_iterations hypotheses), the same height band above the
//      plane, the same minimum height, and the cluster's centroid inside the plane inliers' convex
//      hull (pcl::ConvexHull) as graspd's SupportFootprint does. Before timing, (b)'s objects are
//      matched to graspd's: the counts must be equal and every centroid within 1 cm, else the
//      benchmark stops with an error (a ratio of different work means nothing).
// Run through bench/run_plan_bench.sh, which pins one core, repeats 20 times
// and reports medians and ratios.

#include <benchmark/benchmark.h>

#include <pcl/common/centroid.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/project_inliers.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/extract_polygonal_prism_data.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/convex_hull.h>

#include <Eigen/Eigenvalues>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/io/cloud_file.h"
#include "core/pipelines/tabletop/tabletop_pipeline.h"
#include "tests/support/pcl_oracle.h"
#include "tests/support/test_data.h"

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

using ::graspd::testing::DataDir;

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

using PclCloud = pcl::PointCloud<pcl::PointXYZ>;

// The finite points in the workspace as PCL points, then PCL's voxel grid: the same O(N) pass
// graspd does in its "crop" stage, then its "downsample".
PclCloud::Ptr PclCropAndVoxelize(const PointCloud& cloud, const AxisAlignedBox& ws, float leaf_m) {
  auto in = pcl::make_shared<PclCloud>();
  in->reserve(cloud.size());
  for (const auto& p : cloud.points) {
    if (IsFinite(p) && ws.Contains(p)) in->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  return testing::PclVoxel(in, leaf_m);
}

// Mean, covariance and eigen decomposition of one cluster (what a box fit costs); the centroid.
Eigen::Vector4f PclPca(const PclCloud& points, const pcl::PointIndices& cluster) {
  Eigen::Vector4f centroid = Eigen::Vector4f::Zero();
  Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
  pcl::computeMeanAndCovarianceMatrix(points, cluster, cov, centroid);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eig(cov);
  benchmark::DoNotOptimize(eig.eigenvectors());
  return centroid;
}

void BM_PclTextbook(benchmark::State& state, const Scene* scene) {
  const PointCloud& cloud = Load(*scene);
  const AxisAlignedBox ws = Workspace(*scene);
  std::size_t objects = 0;
  for (auto _ : state) {
    const PclCloud::Ptr voxels = PclCropAndVoxelize(cloud, ws, 0.005f);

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

    const std::vector<pcl::PointIndices> clusters = testing::PclClusters(rest, 0.02, 40, 200000);
    for (const auto& c : clusters) benchmark::DoNotOptimize(PclPca(*rest, c));
    objects = clusters.size();
  }
  state.counters["clusters"] = static_cast<double>(objects);
}

// (b): graspd's stages with PCL's implementations (see the top of this file). Returns the centroids
// of the objects it keeps, in the order found.
std::vector<Eigen::Vector3d> PclLikeForLike(const PointCloud& cloud, const AxisAlignedBox& ws,
                                            const TabletopPlannerConfig& config) {
  using Cloud = PclCloud;
  const Cloud::Ptr voxels = PclCropAndVoxelize(cloud, ws, static_cast<float>(config.voxel_size_m));

  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setMaxIterations(config.plane_iterations);
  seg.setDistanceThreshold(config.plane_distance_m);
  seg.setInputCloud(voxels);
  auto inliers = pcl::make_shared<pcl::PointIndices>();
  auto coeffs = pcl::make_shared<pcl::ModelCoefficients>();
  seg.segment(*inliers, *coeffs);
  if (inliers->indices.size() < 3) return {};
  // Normal towards the sensor (the origin), as graspd orients it.
  Eigen::Vector4d plane(coeffs->values[0], coeffs->values[1], coeffs->values[2], coeffs->values[3]);
  plane /= plane.head<3>().norm();
  if (plane[3] < 0) plane = -plane;

  // The footprint: the convex hull of the inliers projected onto the plane.
  auto projected = pcl::make_shared<Cloud>();
  pcl::ProjectInliers<pcl::PointXYZ> project;
  project.setModelType(pcl::SACMODEL_PLANE);
  project.setInputCloud(voxels);
  project.setIndices(inliers);
  project.setModelCoefficients(coeffs);
  project.filter(*projected);
  Cloud hull;
  pcl::ConvexHull<pcl::PointXYZ> chull;
  chull.setDimension(2);
  chull.setInputCloud(projected);
  chull.reconstruct(hull);

  // The height band above the plane, as graspd's "cluster" stage.
  auto above = pcl::make_shared<Cloud>();
  for (const auto& p : voxels->points) {
    const double h = plane.head<3>().dot(p.getVector3fMap().cast<double>()) + plane[3];
    if (h > config.object_clearance_m && h <= config.max_object_height_m) above->push_back(p);
  }
  std::vector<Eigen::Vector3d> centroids;
  if (above->empty()) return centroids;
  const std::vector<pcl::PointIndices> clusters = testing::PclClusters(
      above, config.cluster_tolerance_m, config.min_cluster_points, config.max_cluster_points);
  for (const auto& c : clusters) {
    const Eigen::Vector4f centroid = PclPca(*above, c);
    double top = 0;
    for (int i : c.indices) {
      const auto& p = (*above)[static_cast<std::size_t>(i)];
      top = std::max(top, plane.head<3>().dot(p.getVector3fMap().cast<double>()) + plane[3]);
    }
    if (top < config.min_object_height_m) continue;
    if (!pcl::isPointIn2DPolygon(pcl::PointXYZ(centroid.x(), centroid.y(), centroid.z()), hull)) {
      continue;
    }
    centroids.push_back(centroid.head<3>().cast<double>());
  }
  return centroids;
}

// Empty when (b) found the same objects as graspd (each graspd centroid has its own (b) centroid
// within 1 cm), else why not.
std::string CompareObjects(const PlanResult& graspd, const std::vector<Eigen::Vector3d>& pcl,
                           double* max_distance_m) {
  *max_distance_m = 0;
  if (graspd.objects.size() != pcl.size()) {
    const auto list = [](const auto& points) {
      std::string text;
      char buf[64];
      for (const Eigen::Vector3d& p : points) {
        std::snprintf(buf, sizeof buf, " (%.3f %.3f %.3f)", p.x(), p.y(), p.z());
        text.append(buf);
      }
      return text;
    };
    std::vector<Eigen::Vector3d> ours;
    for (const DetectedObject& o : graspd.objects) ours.push_back(o.centroid_F);
    std::string why = "graspd found " + std::to_string(ours.size()) + " objects";
    why.append(list(ours)).append(", PCL ").append(std::to_string(pcl.size())).append(list(pcl));
    return why;
  }
  std::vector<bool> taken(pcl.size(), false);
  for (const DetectedObject& o : graspd.objects) {
    std::size_t best = pcl.size();
    double best_d = 0.01;
    for (std::size_t k = 0; k < pcl.size(); ++k) {
      const double d = (pcl[k] - o.centroid_F).norm();
      if (!taken[k] && d <= best_d) best = k, best_d = d;
    }
    if (best == pcl.size()) {
      return "graspd object " + std::to_string(o.id) + " has no PCL object within 1 cm";
    }
    taken[best] = true;
    *max_distance_m = std::max(*max_distance_m, best_d);
  }
  return {};
}

void BM_PclLikeForLike(benchmark::State& state, const Scene* scene) {
  const PointCloud& cloud = Load(*scene);
  const AxisAlignedBox ws = Workspace(*scene);
  const TabletopPlannerConfig config;
  TabletopRequest req;
  req.workspace = ws;
  const Result<PlanResult> reference = TabletopPlanner(config).Plan(cloud, req);
  if (!reference.ok()) {
    state.SkipWithError(reference.error().ToString().c_str());
    return;
  }
  double max_distance_m = 0;
  const std::string mismatch =
      CompareObjects(*reference, PclLikeForLike(cloud, ws, config), &max_distance_m);
  if (!mismatch.empty()) {
    state.SkipWithError(("not like for like: " + mismatch).c_str());
    return;
  }
  std::size_t objects = 0;
  for (auto _ : state) objects = PclLikeForLike(cloud, ws, config).size();
  state.counters["objects"] = static_cast<double>(objects);
  state.counters["max_centroid_diff_mm"] = 1000.0 * max_distance_m;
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
    benchmark::RegisterBenchmark((std::string("PclLikeForLike/") + s.name).c_str(),
                                 BM_PclLikeForLike, &s)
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

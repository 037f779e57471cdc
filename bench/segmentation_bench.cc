// Pipeline B's class-aware segmentation: SegmentObject per method on a
// representative labelled cloud (2–6k points, the 4 mm voxel grid included),
// with the textbook PCL calls (VoxelGrid + SACSegmentation[FromNormals]) on
// the same clouds as baselines, and SegmentObjects on a frame of six objects
// with 2 threads against 1 in the same run (counter speedup = serial /
// parallel, medians over the iterations).
#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <benchmark/benchmark.h>

#include "core/io/cloud_file.h"
#include "core/object_segmentation/parallel_segmentation.h"
#include "tests/core/object_segmentation/primitive_clouds.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

using testing::kSensor_F;
using testing::kUp_F;
using testing::NoisyPoints;

const Eigen::Vector3d kX = Eigen::Vector3d::UnitX(), kY = Eigen::Vector3d::UnitY(),
                      kZ = Eigen::Vector3d::UnitZ();

using ::graspd::testing::DataDir;

// The GPD tutorial's spray can: a real 4,467-point object cloud.
const PointCloud& Krylon() {
  static const PointCloud cloud = [] {
    const auto path = DataDir() / "clouds/gpd/krylon.pcd";
    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    Result<PointCloud> read = ReadCloudFile(bytes.str(), CloudFileFormat::kPcd, path.string());
    if (!read.ok()) throw std::runtime_error(read.error().ToString());
    return std::move(read).value();
  }();
  return cloud;
}

PointCloud BoxOnTable() {
  NoisyPoints scene(1);
  scene.AddRectangle({0, 0, 0}, kX, kY, 0.3, 0.3, 0.005);
  scene.AddBox({0.05, 0.02, 0}, 0.08, 0.06, 0.12, 0.004);
  return scene.Cloud();
}
PointCloud Door() {
  NoisyPoints scene(2);
  scene.AddRectangle({0, 0.3, 0.55}, kX, kZ, 0.4, 0.5, 0.006);
  scene.AddRectangle({0.15, 0.24, 0.55}, kX, kZ, 0.02, 0.2, 0.003);
  scene.AddRectangle({0.14, 0.25, 0.55}, kY, kZ, 0.02, 0.2, 0.003);
  scene.AddRectangle({0.16, 0.25, 0.55}, kY, kZ, 0.02, 0.2, 0.003);
  return scene.Cloud();
}
PointCloud BallOnTable() {
  NoisyPoints scene(3);
  scene.AddRectangle({0, 0, 0}, kX, kY, 0.2, 0.2, 0.005);
  scene.AddSphereCap({0, 0, 0.04}, 0.04, 0.002, kSensor_F);
  return scene.Cloud();
}
PointCloud CupOnTable() {
  NoisyPoints scene(4);
  scene.AddRectangle({0, 0, 0}, kX, kY, 0.2, 0.2, 0.005);
  scene.AddCylinderSide({0, 0, 0}, 0.04, 0.1, 0.002, kSensor_F);
  return scene.Cloud();
}
PointCloud TwoBlobs() {
  NoisyPoints scene(5);
  scene.AddSphereCap({0, 0, 0.07}, 0.07, 0.003, kSensor_F);
  scene.AddSphereCap({0.3, 0, 0.04}, 0.04, 0.003, kSensor_F);
  return scene.Cloud();
}

SegmentationContext Context(bool with_support) {
  SegmentationContext context;
  context.sensor_origin_F = kSensor_F;
  context.up_F = kUp_F;
  if (with_support) context.support_plane_F = Plane{kUp_F, 0.0};
  return context;
}

struct MethodCase {
  SegmentationMethod method;
  PointCloud (*cloud)();
  bool with_support;
};

const MethodCase kCases[] = {
    {SegmentationMethod::kPlanar, BoxOnTable, false},
    {SegmentationMethod::kVerticalPlanarWithHandle, Door, false},
    {SegmentationMethod::kHorizontalPlanar, BoxOnTable, false},
    {SegmentationMethod::kTabletop, BoxOnTable, false},
    {SegmentationMethod::kCylinder, CupOnTable, true},
    {SegmentationMethod::kSphere, BallOnTable, true},
    {SegmentationMethod::kRegionGrowing, TwoBlobs, false},
    {SegmentationMethod::kNone, BoxOnTable, false},
};

void SetPointCounters(benchmark::State& state, const ObjectSegment& segment) {
  state.counters["input_points"] = static_cast<double>(segment.input_points);
  state.counters["segmented_points"] = static_cast<double>(segment.segmented_points);
  state.counters["result_points"] = static_cast<double>(segment.points.size());
}

void BM_SegmentObject(benchmark::State& state) {
  const MethodCase& c = kCases[state.range(0)];
  const PointCloud cloud = c.cloud();
  const SegmentationContext context = Context(c.with_support);
  const SegmentationConfig config;
  state.SetLabel(SegmentationMethodName(c.method));
  ObjectSegment last;
  for (auto _ : state) {
    Result<ObjectSegment> segment = SegmentObject(cloud, c.method, context, config);
    if (!segment.ok()) {
      state.SkipWithError(segment.error().ToString().c_str());
      break;
    }
    last = std::move(segment).value();
    benchmark::DoNotOptimize(last);
  }
  SetPointCounters(state, last);
}
BENCHMARK(BM_SegmentObject)->DenseRange(0, 7)->Unit(benchmark::kMillisecond);

void BM_SegmentObjectKrylonCylinder(benchmark::State& state) {
  const PointCloud& cloud = Krylon();
  SegmentationContext context;
  ObjectSegment last;
  for (auto _ : state) {
    Result<ObjectSegment> segment =
        SegmentObject(cloud, SegmentationMethod::kCylinder, context, {});
    if (!segment.ok()) {
      state.SkipWithError(segment.error().ToString().c_str());
      break;
    }
    last = std::move(segment).value();
  }
  SetPointCounters(state, last);
  state.counters["radius_mm"] = last.cylinder ? last.cylinder->radius_m * 1000 : 0.0;
}
BENCHMARK(BM_SegmentObjectKrylonCylinder)->Unit(benchmark::kMillisecond);

// Baselines: the textbook PCL calls, same clouds, same parameters.
pcl::PointCloud<pcl::PointXYZ>::Ptr PclVoxelized(const PointCloud& cloud) {
  auto raw = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const Eigen::Vector3f& p : cloud.points) {
    if (IsFinite(p)) raw->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(raw);
  grid.setLeafSize(0.004f, 0.004f, 0.004f);
  grid.filter(*out);
  return out;
}

void BM_PclPlaneBaseline(benchmark::State& state) {
  const PointCloud cloud = BoxOnTable();
  std::size_t inliers = 0;
  for (auto _ : state) {
    const auto voxels = PclVoxelized(cloud);
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setMaxIterations(1000);
    seg.setDistanceThreshold(0.01);
    seg.setInputCloud(voxels);
    pcl::PointIndices indices;
    pcl::ModelCoefficients coefficients;
    seg.segment(indices, coefficients);
    inliers = indices.indices.size();
  }
  state.counters["result_points"] = static_cast<double>(inliers);
}
BENCHMARK(BM_PclPlaneBaseline)->Unit(benchmark::kMillisecond);

void PclCylinderBaseline(benchmark::State& state, const PointCloud& cloud) {
  std::size_t inliers = 0;
  for (auto _ : state) {
    const auto voxels = PclVoxelized(cloud);
    auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(voxels);
    ne.setSearchMethod(tree);
    ne.setRadiusSearch(0.02);
    auto normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
    ne.compute(*normals);
    pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_CYLINDER);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setNormalDistanceWeight(0.1);
    seg.setMaxIterations(1000);
    seg.setDistanceThreshold(0.01);
    seg.setRadiusLimits(0.01, 0.25);
    seg.setInputCloud(voxels);
    seg.setInputNormals(normals);
    pcl::PointIndices indices;
    pcl::ModelCoefficients coefficients;
    seg.segment(indices, coefficients);
    inliers = indices.indices.size();
  }
  state.counters["result_points"] = static_cast<double>(inliers);
}
void BM_PclCylinderBaselineKrylon(benchmark::State& state) { PclCylinderBaseline(state, Krylon()); }
BENCHMARK(BM_PclCylinderBaselineKrylon)->Unit(benchmark::kMillisecond);

// A frame of six detections, 2.5–6k points each.
std::vector<LabelledCloud> Frame() {
  const std::pair<const char*, PointCloud (*)()> objects[] = {
      {"cup", CupOnTable},  {"orange", BallOnTable}, {"refrigerator", Door},
      {"book", BoxOnTable}, {"dog", TwoBlobs},       {"mouse", BoxOnTable},
  };
  std::vector<LabelledCloud> frame;
  for (const auto& [label, make] : objects) {
    LabelledCloud object;
    object.id = static_cast<std::uint32_t>(frame.size() + 1);
    object.detection.label = label;
    object.cloud = make();
    frame.push_back(std::move(object));
  }
  return frame;
}

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

void BM_SegmentObjects(benchmark::State& state) {
  const std::vector<LabelledCloud> frame = Frame();
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto results = SegmentObjects(frame, ClassMethodTable::BuiltIn(), Context(true), {}, threads);
    benchmark::DoNotOptimize(results);
  }
  state.counters["objects"] = static_cast<double>(frame.size());
}
BENCHMARK(BM_SegmentObjects)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

// 1 and 2 threads alternately in the same loop, so both see the same machine.
void BM_SegmentObjectsSpeedup(benchmark::State& state) {
  const std::vector<LabelledCloud> frame = Frame();
  std::vector<double> serial_ms, parallel_ms;
  for (auto _ : state) {
    for (const int threads : {1, 2}) {
      const auto start = std::chrono::steady_clock::now();
      auto results = SegmentObjects(frame, ClassMethodTable::BuiltIn(), Context(true), {}, threads);
      benchmark::DoNotOptimize(results);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      (threads == 1 ? serial_ms : parallel_ms).push_back(ms);
    }
  }
  state.counters["serial_ms"] = Median(serial_ms);
  state.counters["parallel2_ms"] = Median(parallel_ms);
  state.counters["speedup"] = Median(serial_ms) / Median(parallel_ms);
}
BENCHMARK(BM_SegmentObjectsSpeedup)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace graspd

BENCHMARK_MAIN();

#pragma once
// Voxel-grid downsampling: one point per occupied voxel, at the centroid of
// the points in it (as pcl::VoxelGrid), keeping the source index of the
// voxel's first point. Output order follows first occurrence, which keeps the
// image-row locality of organized input. O(N) expected. Thread-safe.

#include "core/segmentation/sampled_points.h"

namespace graspd {

struct VoxelDownsampleResult {
  SampledPoints points;
  std::size_t dropped_out_of_range = 0;  // points farther than 2^20 voxels from the origin
};

// Precondition: voxel_size_m > 0 and finite input points.
VoxelDownsampleResult VoxelDownsample(const SampledPoints& input, float voxel_size_m);

}  // namespace graspd

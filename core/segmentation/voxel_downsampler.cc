#include "core/segmentation/voxel_downsampler.h"

#include "core/common/check.h"
#include "core/segmentation/voxel_key.h"

namespace graspd {

VoxelDownsampleResult VoxelDownsample(const SampledPoints& input, float voxel_size_m) {
  GRASPD_CHECK(voxel_size_m > 0.0f);
  const float inv = 1.0f / voxel_size_m;
  // A 5 mm grid keeps roughly one point in eight of a close-range scan.
  internal::CellIndexMap map(input.size() / 8 + 16);
  std::vector<Eigen::Vector3f> sums;
  std::vector<std::uint32_t> counts;
  VoxelDownsampleResult result;
  result.points.source_index.reserve(input.size() / 4 + 1);
  sums.reserve(input.size() / 4 + 1);
  counts.reserve(input.size() / 4 + 1);

  // Consecutive points of an organized scan usually share a voxel: remembering
  // the last one skips most hash probes.
  std::uint64_t last_key = ~std::uint64_t{0};
  std::uint32_t last_value = 0;
  for (std::size_t i = 0; i < input.size(); ++i) {
    const Eigen::Vector3f& p = input.points[i];
    std::uint64_t key;
    if (!internal::CellKey(p, inv, &key)) {
      ++result.dropped_out_of_range;
      continue;
    }
    if (key != last_key) {
      bool inserted = false;
      last_value = map.FindOrInsert(key, &inserted);
      last_key = key;
      if (inserted) {
        sums.push_back(Eigen::Vector3f::Zero());
        counts.push_back(0);
        result.points.source_index.push_back(input.source_index[i]);
      }
    }
    sums[last_value] += p;
    ++counts[last_value];
  }
  result.points.points.resize(sums.size());
  for (std::size_t v = 0; v < sums.size(); ++v) {
    result.points.points[v] = sums[v] / static_cast<float>(counts[v]);
  }
  return result;
}

}  // namespace graspd

#include "core/segmentation/euclidean_clusterer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include "core/common/check.h"
#include "core/segmentation/voxel_key.h"

namespace graspd {
namespace {

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), 0u);
  }
  std::uint32_t Find(std::uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];  // path halving
      x = parent_[x];
    }
    return x;
  }
  void Union(std::uint32_t a, std::uint32_t b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace

// Cells of side tolerance / sqrt(3): any two points in one cell are within
// the tolerance, so a cell is connected as a whole and only pairs of
// different cells need point tests, each stopping at the first close pair.
// This is exact Euclidean clustering at a fraction of the distance tests.
std::vector<std::vector<std::uint32_t>> ExtractEuclideanClusters(
    const std::vector<Eigen::Vector3f>& points, const EuclideanClusterConfig& config) {
  GRASPD_CHECK(config.tolerance_m > 0);
  const std::size_t n = points.size();
  if (n == 0) return {};
  const auto tol = static_cast<float>(config.tolerance_m);
  const float tol2 = tol * tol;
  const float cell = tol / std::sqrt(3.0f) * 0.9999f;
  const float inv = 1.0f / cell;

  // Bucket points by cell (counting sort over dense cell ids).
  internal::CellIndexMap cells(n / 2 + 16);
  std::vector<std::uint32_t> cell_of(n, internal::CellIndexMap::kAbsent);
  std::vector<std::uint64_t> cell_key;
  cell_key.reserve(n / 2 + 1);
  for (std::uint32_t i = 0; i < n; ++i) {
    std::uint64_t key;
    if (!internal::CellKey(points[i], inv, &key)) continue;  // stays a singleton
    bool inserted = false;
    cell_of[i] = cells.FindOrInsert(key, &inserted);
    if (inserted) cell_key.push_back(key);
  }
  const std::size_t num_cells = cell_key.size();
  std::vector<std::uint32_t> begin(num_cells + 1, 0);
  for (auto c : cell_of) {
    if (c != internal::CellIndexMap::kAbsent) ++begin[c + 1];
  }
  std::partial_sum(begin.begin(), begin.end(), begin.begin());
  std::vector<std::uint32_t> members(begin[num_cells]);
  {
    std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
    for (std::uint32_t i = 0; i < n; ++i) {
      if (cell_of[i] != internal::CellIndexMap::kAbsent) members[fill[cell_of[i]]++] = i;
    }
  }

  // Half of the neighbour offsets (each unordered cell pair once) whose cells
  // can hold points closer than the tolerance.
  struct Offset {
    int dx, dy, dz;
  };
  std::vector<Offset> offsets;
  for (int dx = -2; dx <= 2; ++dx) {
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dz = -2; dz <= 2; ++dz) {
        if (std::make_tuple(dx, dy, dz) <= std::make_tuple(0, 0, 0)) continue;
        const auto gap = [](int d) { return static_cast<float>(std::max(std::abs(d) - 1, 0)); };
        const float min_dist2 =
            (gap(dx) * gap(dx) + gap(dy) * gap(dy) + gap(dz) * gap(dz)) * cell * cell;
        if (min_dist2 < tol2) offsets.push_back({dx, dy, dz});
      }
    }
  }

  DisjointSets sets(num_cells);
  for (std::uint32_t c = 0; c < num_cells; ++c) {
    for (const Offset& o : offsets) {
      std::uint64_t nkey;
      if (!internal::NeighborKey(cell_key[c], o.dx, o.dy, o.dz, &nkey)) continue;
      const std::uint32_t nc = cells.Find(nkey);
      if (nc == internal::CellIndexMap::kAbsent) continue;
      if (sets.Find(c) == sets.Find(nc)) continue;
      bool close = false;
      for (std::uint32_t a = begin[c]; a < begin[c + 1] && !close; ++a) {
        const Eigen::Vector3f& p = points[members[a]];
        for (std::uint32_t b = begin[nc]; b < begin[nc + 1]; ++b) {
          if ((p - points[members[b]]).squaredNorm() <= tol2) {
            close = true;
            break;
          }
        }
      }
      if (close) sets.Union(c, nc);
    }
  }

  std::vector<std::uint32_t> root_cluster(num_cells, internal::CellIndexMap::kAbsent);
  std::vector<std::vector<std::uint32_t>> clusters;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (cell_of[i] == internal::CellIndexMap::kAbsent) {
      clusters.push_back({i});
      continue;
    }
    const std::uint32_t r = sets.Find(cell_of[i]);
    if (root_cluster[r] == internal::CellIndexMap::kAbsent) {
      root_cluster[r] = static_cast<std::uint32_t>(clusters.size());
      clusters.emplace_back();
    }
    clusters[root_cluster[r]].push_back(i);
  }
  std::erase_if(clusters, [&](const auto& c) {
    return c.size() < config.min_points || c.size() > config.max_points;
  });
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return clusters;
}

}  // namespace graspd

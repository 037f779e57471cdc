#pragma once
// kNN outlier removal as in Dex-Net AR (docs/architecture.md, Pipeline D): a point is dropped
// when the mean Euclidean distance to its k nearest other points exceeds
// epsilon. Exact: the kept set is the one a brute-force kNN gives (distances
// in double from the float coordinates; neighbours are other finite points,
// duplicates included, the point itself excluded by index). With fewer than
// k + 1 finite points the mean runs over all the other points; a lone point
// is dropped. Non-finite points are dropped and are nobody's neighbour.
//
// How: points are bucketed in a hashed grid of cubic cells (edge epsilon by
// default) and searched ring by ring of cells around their own. After rings
// 0..R every point within r = R * cell + (distance to the own cell's nearest
// face) is found, so the search decides as soon as either bound settles it:
// the k best found so far have mean <= epsilon (an upper bound of the true
// mean: keep), or (sum of those within r + r for each missing one) / k >
// epsilon (a lower bound: drop). Most points stop after their own cell. A
// point that would need more cells than the grid holds is resolved by a scan
// of all points. Parallel over cells (TBB, `threads`). Thread-safe.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/result.h"

namespace graspd {

struct KnnOutlierOptions {
  int k = 10;                // neighbours averaged
  double epsilon_m = 0.005;  // drop when their mean distance exceeds this
  double cell_m = 0.0;       // grid cell edge; 0 = epsilon_m, shrunk (to >= epsilon / 4)
                             // when cells hold more than 6 points on average
  int threads = 2;           // TBB workers
};

struct KnnOutlierResult {
  std::vector<std::uint32_t> kept;  // indices into the input, ascending
  std::size_t finite_points = 0;
  std::size_t removed = 0;           // finite points dropped as outliers
  std::size_t decided_own_cell = 0;  // points settled by their own cell alone
  std::size_t full_scans = 0;        // points resolved by scanning all points
  std::size_t cells = 0;             // occupied grid cells
};

// INVALID_ARGUMENT naming `field_prefix`.knn_k (outside [1, 256]: the ring
// search's cost grows with k^3 on sparse clouds), .knn_epsilon_m (not
// finite or <= 0), .cell_m (negative or not finite), .threads (< 1).
Result<KnnOutlierResult> RemoveKnnOutliers(const std::vector<Eigen::Vector3f>& points,
                                           const KnnOutlierOptions& options,
                                           const std::string& field_prefix = "cleaning");

}  // namespace graspd

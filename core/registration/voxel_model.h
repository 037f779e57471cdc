#pragma once
// Internal to core/registration: the model's voxel grid. Each occupied voxel
// keeps the running mean of every view point that fell in it, so the model
// holds one point per voxel however many views were merged, and a point
// seen by many views settles at their mean instead of drifting with the
// latest. Not thread-safe.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace graspd::internal {

class VoxelModel {
 public:
  // Empties the grid and sets its voxel edge (> 0).
  void Reset(double voxel_m);
  // Merges points (frame W, finite); points beyond 2^20 voxels from the
  // origin are dropped.
  void Add(const std::vector<Eigen::Vector3f>& points_W);
  // Doubles the voxel edge (merging voxels) until at most max_points remain.
  void CoarsenTo(std::size_t max_points);

  double voxel_m() const { return voxel_m_; }
  std::size_t size() const { return means_.size(); }
  bool empty() const { return means_.empty(); }
  // One mean per voxel, in the order the voxels were first occupied.
  const std::vector<Eigen::Vector3f>& points() const { return means_; }

 private:
  struct Cell {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::uint64_t count = 0;
  };
  void AddCell(const Eigen::Vector3d& sum, std::uint64_t count);

  double voxel_m_ = 0.0;
  std::unordered_map<std::uint64_t, std::uint32_t> index_;  // key -> cell
  std::vector<Cell> cells_;
  std::vector<Eigen::Vector3f> means_;
};

}  // namespace graspd::internal

#include "core/registration/voxel_model.h"

#include <cmath>
#include <utility>

#include "core/common/check.h"

namespace graspd::internal {
namespace {

constexpr double kCellLimit = 1 << 20;  // 21 bits per axis

bool CellKey(const Eigen::Vector3d& p, double inv_voxel, std::uint64_t* key) {
  std::uint64_t packed = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const double cell = std::floor(p[axis] * inv_voxel);
    if (!(cell >= -kCellLimit && cell < kCellLimit)) return false;  // also NaN
    packed = (packed << 21) | static_cast<std::uint64_t>(cell + kCellLimit);
  }
  *key = packed;
  return true;
}

}  // namespace

void VoxelModel::Reset(double voxel_m) {
  GRASPD_CHECK(voxel_m > 0.0);
  voxel_m_ = voxel_m;
  index_.clear();
  cells_.clear();
  means_.clear();
}

void VoxelModel::AddCell(const Eigen::Vector3d& sum, std::uint64_t count) {
  std::uint64_t key = 0;
  if (!CellKey(sum / static_cast<double>(count), 1.0 / voxel_m_, &key)) return;
  const auto [it, inserted] = index_.try_emplace(key, static_cast<std::uint32_t>(cells_.size()));
  if (inserted) {
    cells_.push_back(Cell{});
    means_.emplace_back();
  }
  Cell& cell = cells_[it->second];
  cell.sum += sum;
  cell.count += count;
  means_[it->second] = (cell.sum / static_cast<double>(cell.count)).cast<float>();
}

void VoxelModel::Add(const std::vector<Eigen::Vector3f>& points_W) {
  for (const Eigen::Vector3f& p : points_W) AddCell(p.cast<double>(), 1);
}

void VoxelModel::CoarsenTo(std::size_t max_points) {
  while (means_.size() > max_points && max_points > 0) {
    std::vector<Cell> old = std::move(cells_);
    Reset(2.0 * voxel_m_);
    for (const Cell& cell : old) AddCell(cell.sum, cell.count);
  }
}

}  // namespace graspd::internal

#pragma once
// Integer grid cells packed into 64-bit keys and a flat open-addressing map
// from key to a dense index. Internal to core/segmentation: the std
// unordered_map costs a node allocation per cell, which dominates voxel
// filtering of a 300k-point frame.

#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/common/check.h"

namespace graspd::internal {

// 21 bits per axis, offset binary: cells in [-2^20, 2^20) are representable.
inline constexpr std::int64_t kCellLimit = std::int64_t{1} << 20;

// Packs the cell of `p` for cells of size 1 / inv_cell; false when the cell is
// out of the representable range (the caller drops the point).
inline bool CellKey(const Eigen::Vector3f& p, float inv_cell, std::uint64_t* key) {
  const float fx = p.x() * inv_cell;
  const float fy = p.y() * inv_cell;
  const float fz = p.z() * inv_cell;
  constexpr float kLim = static_cast<float>(kCellLimit);
  if (!(fx >= -kLim && fx < kLim && fy >= -kLim && fy < kLim && fz >= -kLim && fz < kLim)) {
    return false;
  }
  // floor by truncation and correction: std::floor is a library call on
  // baseline x86-64 (no SSE4.1 round), and this runs per point per frame.
  const auto floor_to_int = [](float f) {
    const auto i = static_cast<std::int64_t>(f);
    return i - (f < static_cast<float>(i) ? 1 : 0);
  };
  const auto ux = static_cast<std::uint64_t>(floor_to_int(fx) + kCellLimit);
  const auto uy = static_cast<std::uint64_t>(floor_to_int(fy) + kCellLimit);
  const auto uz = static_cast<std::uint64_t>(floor_to_int(fz) + kCellLimit);
  *key = (ux << 42) | (uy << 21) | uz;
  return true;
}

// The key of the cell offset by (dx, dy, dz) from `key`; false at the range edge.
inline bool NeighborKey(std::uint64_t key, int dx, int dy, int dz, std::uint64_t* out) {
  constexpr std::uint64_t kMask = (std::uint64_t{1} << 21) - 1;
  const std::int64_t x = static_cast<std::int64_t>((key >> 42) & kMask) + dx;
  const std::int64_t y = static_cast<std::int64_t>((key >> 21) & kMask) + dy;
  const std::int64_t z = static_cast<std::int64_t>(key & kMask) + dz;
  constexpr std::int64_t kMax = 2 * kCellLimit;
  if (x < 0 || y < 0 || z < 0 || x >= kMax || y >= kMax || z >= kMax) return false;
  *out = (static_cast<std::uint64_t>(x) << 42) | (static_cast<std::uint64_t>(y) << 21) |
         static_cast<std::uint64_t>(z);
  return true;
}

// Key -> dense value (0, 1, 2, ... in insertion order). Open addressing with
// linear probing, kept at most half full; starts at a power of two >= 2 *
// expected_keys and doubles when needed (a small table stays in cache).
class CellIndexMap {
 public:
  static constexpr std::uint32_t kAbsent = 0xFFFFFFFFu;

  explicit CellIndexMap(std::size_t expected_keys) {
    std::size_t cap = 16;
    while (cap < 2 * expected_keys) cap <<= 1;
    mask_ = cap - 1;
    slots_.assign(cap, Slot{});
  }

  // The value for `key`, inserting the next dense index when absent.
  std::uint32_t FindOrInsert(std::uint64_t key, bool* inserted) {
    std::size_t slot = Hash(key) & mask_;
    while (true) {
      Slot& s = slots_[slot];
      if (s.key == key) {
        *inserted = false;
        return s.value;
      }
      if (s.key == kEmpty) {
        if (size_ + 1 > (mask_ + 1) / 2) {
          Grow();
          return FindOrInsert(key, inserted);
        }
        s.key = key;
        s.value = size_;
        *inserted = true;
        return size_++;
      }
      slot = (slot + 1) & mask_;
    }
  }

  std::uint32_t Find(std::uint64_t key) const {
    std::size_t slot = Hash(key) & mask_;
    while (true) {
      const Slot& s = slots_[slot];
      if (s.key == key) return s.value;
      if (s.key == kEmpty) return kAbsent;
      slot = (slot + 1) & mask_;
    }
  }

  std::uint32_t size() const { return size_; }

 private:
  // Packed keys never have the top bit set (3 x 21 bits), so it marks empty.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  // Key and value side by side: a probe costs one cache line, not two.
  struct Slot {
    std::uint64_t key = kEmpty;
    std::uint32_t value = 0;
  };

  void Grow() {
    std::vector<Slot> old(2 * (mask_ + 1));
    old.swap(slots_);
    mask_ = slots_.size() - 1;
    for (const Slot& s : old) {
      if (s.key == kEmpty) continue;
      std::size_t slot = Hash(s.key) & mask_;
      while (slots_[slot].key != kEmpty) slot = (slot + 1) & mask_;
      slots_[slot] = s;
    }
  }

  static std::size_t Hash(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  std::uint32_t size_ = 0;
};

}  // namespace graspd::internal

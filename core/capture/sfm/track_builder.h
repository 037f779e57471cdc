#pragma once
// Feature tracks across frames: the union of pairwise keypoint matches
// (union-find over (frame, keypoint) nodes). A track that would hold two
// keypoints of the same frame is inconsistent (a wrong match chained two
// points) and is dropped. Not thread-safe for concurrent AddMatch.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace graspd {

struct KeypointRef {
  std::uint32_t frame = 0;
  std::uint32_t keypoint = 0;
  bool operator==(const KeypointRef&) const = default;
};

class TrackBuilder {
 public:
  // keypoints_per_frame[f] = number of keypoints of frame f.
  explicit TrackBuilder(const std::vector<std::size_t>& keypoints_per_frame);

  // Joins the tracks of a and b. Indices must be in range (GRASPD_CHECK).
  void AddMatch(KeypointRef a, KeypointRef b);

  // Tracks with at least min_length (and 2) observations, each sorted by
  // frame, ordered by first observation; inconsistent tracks are left out and
  // counted in *inconsistent when given.
  std::vector<std::vector<KeypointRef>> Tracks(std::size_t min_length,
                                               std::size_t* inconsistent = nullptr) const;

 private:
  std::size_t Node(KeypointRef ref) const;
  std::size_t Find(std::size_t node) const;

  std::vector<std::size_t> offsets_;  // first node of each frame; last = node count
  mutable std::vector<std::size_t> parent_;
  std::vector<std::uint32_t> rank_;
  std::vector<bool> matched_;  // nodes that took part in a match
};

}  // namespace graspd

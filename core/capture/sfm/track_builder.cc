#include "core/capture/sfm/track_builder.h"

#include <algorithm>
#include <unordered_map>

#include "core/common/check.h"

namespace graspd {

TrackBuilder::TrackBuilder(const std::vector<std::size_t>& keypoints_per_frame) {
  offsets_.reserve(keypoints_per_frame.size() + 1);
  std::size_t total = 0;
  for (std::size_t n : keypoints_per_frame) {
    offsets_.push_back(total);
    total += n;
  }
  offsets_.push_back(total);
  parent_.resize(total);
  for (std::size_t i = 0; i < total; ++i) parent_[i] = i;
  rank_.assign(total, 0);
  matched_.assign(total, false);
}

std::size_t TrackBuilder::Node(KeypointRef ref) const {
  GRASPD_CHECK(ref.frame + 1 < offsets_.size());
  const std::size_t node = offsets_[ref.frame] + ref.keypoint;
  GRASPD_CHECK(node < offsets_[ref.frame + 1]);
  return node;
}

std::size_t TrackBuilder::Find(std::size_t node) const {
  std::size_t root = node;
  while (parent_[root] != root) root = parent_[root];
  while (parent_[node] != root) {  // path compression
    const std::size_t next = parent_[node];
    parent_[node] = root;
    node = next;
  }
  return root;
}

void TrackBuilder::AddMatch(KeypointRef a, KeypointRef b) {
  const std::size_t na = Node(a), nb = Node(b);
  matched_[na] = matched_[nb] = true;
  std::size_t ra = Find(na);
  std::size_t rb = Find(nb);
  if (ra == rb) return;
  if (rank_[ra] < rank_[rb]) std::swap(ra, rb);
  parent_[rb] = ra;
  if (rank_[ra] == rank_[rb]) ++rank_[ra];
}

std::vector<std::vector<KeypointRef>> TrackBuilder::Tracks(std::size_t min_length,
                                                           std::size_t* inconsistent) const {
  std::unordered_map<std::size_t, std::vector<KeypointRef>> by_root;
  for (std::uint32_t f = 0; f + 1 < offsets_.size(); ++f) {
    for (std::size_t node = offsets_[f]; node < offsets_[f + 1]; ++node) {
      if (!matched_[node]) continue;
      by_root[Find(node)].push_back({f, static_cast<std::uint32_t>(node - offsets_[f])});
    }
  }
  std::vector<std::vector<KeypointRef>> tracks;
  std::size_t dropped = 0;
  for (auto& [root, track] : by_root) {
    if (track.size() < 2 || track.size() < min_length) continue;
    // Nodes were visited in frame order, so repeated frames are adjacent.
    bool consistent = true;
    for (std::size_t i = 1; i < track.size(); ++i) {
      if (track[i].frame == track[i - 1].frame) consistent = false;
    }
    if (!consistent) {
      ++dropped;
      continue;
    }
    tracks.push_back(std::move(track));
  }
  if (inconsistent != nullptr) *inconsistent = dropped;
  // Deterministic order (the map's is not): by first observation.
  std::sort(tracks.begin(), tracks.end(), [](const auto& a, const auto& b) {
    return a.front().frame != b.front().frame ? a.front().frame < b.front().frame
                                              : a.front().keypoint < b.front().keypoint;
  });
  return tracks;
}

}  // namespace graspd

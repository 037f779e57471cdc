#pragma once
// Local maxima of a grasp-quality map inside a box: the "take the best grasp
// inside the detector's box" step of pipeline C (docs/architecture.md, Pipeline C), with the
// semantics of skimage.feature.peak_local_max as the generative-grasping
// papers use it. Cost is proportional to the box (plus a min_distance frame),
// not to the map. Thread-safe.

#include <cstddef>
#include <vector>

#include "core/common/geometry.h"
#include "core/generative/map_view.h"

namespace graspd {

struct PeakSearchOptions {
  // A peak is the maximum of its (2d+1)² window (ties kept), and accepted peaks
  // are more than d apart (Chebyshev), best first.
  int min_distance_px = 20;
  float threshold = 0.2f;      // peaks must be strictly above
  int exclude_border_px = -1;  // peaks this close to the map's edge are ignored; -1 = min_distance
  std::size_t max_peaks = 1;
};

struct Peak {
  int u = 0, v = 0;  // map pixels
  float value = 0;
};

// Peaks whose pixel lies in `box` (clipped to the map); the window of each
// peak may extend outside the box. Empty for an empty box or map.
std::vector<Peak> FindPeaks(const MapView& map, const ImageBox& box,
                            const PeakSearchOptions& options);

}  // namespace graspd

#pragma once
// Single-view completion of an object standing on a support plane: the surface a depth view
// cannot see, hypothesised by extruding the object's footprint to the plane. One view of a box
// shows its top and one or two sides, never the opposite faces an antipodal grasp closes on
// (issue 18); the object must still reach down to the plane it stands on, and across everything
// its visible points cover from above.
//
// Construction, in the plane's frame (up = the plane's normal, on the object's side):
//  - the footprint: the 2-D convex hull of the object's points projected onto the plane;
//  - the walls: points every `step_m` along the hull's boundary, at heights every `step_m` from
//    `min_height_m` up to the local top (the highest object point within `top_radius_m` of the
//    boundary point, measured along the plane; the object's top where none is that near);
//  - carving: a wall point the sensor saw through (FreeSpaceMap: a surface seen beyond it along
//    its ray) is dropped; one in front of what the sensor saw, or where it saw nothing, is kept.
// What is kept is hypothesised, not observed: it is returned apart from the observed points so a
// grasp evaluator can tell them apart. Units: metres; all points in frame F. Pure, thread-safe.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/common/geometry.h"
#include "core/completion/free_space_map.h"

namespace graspd {

struct SupportExtrusionConfig {
  double step_m = 0.004;                  // spacing of the hypothesised wall points
  double min_height_m = 0.004;            // lowest wall point above the plane
  double top_radius_m = 0.02;             // neighbourhood that sets a wall point's top
  double free_space_tolerance_m = 0.008;  // sensor noise allowance of the carving
  std::size_t max_points = 20000;         // cap on hypothesised points (coarser step beyond it)
};

struct ExtrudedSurface {
  std::vector<Eigen::Vector3f> hypothesised_F;  // wall points not seen through by the sensor
  std::size_t wall_points = 0;                  // before carving
  std::size_t carved = 0;                       // dropped as seen-through
};

// `object_F`: the object's observed points (at least 3 finite, else nothing is hypothesised).
// `support_F`: unit normal towards the object. `free_space`: what the view saw as empty.
ExtrudedSurface ExtrudeToSupport(const std::vector<Eigen::Vector3f>& object_F,
                                 const Plane& support_F, const FreeSpaceMap& free_space,
                                 const SupportExtrusionConfig& config = {});

}  // namespace graspd

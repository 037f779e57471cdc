#pragma once
// 2-D convex hull (Andrew's monotone chain) and point-in-convex-polygon, used
// to tell whether an object stands on the support plane's visible extent.

#include <vector>

#include <Eigen/Core>

namespace graspd {

// Counter-clockwise hull without collinear points; fewer than 3 input points
// give them back unchanged (deduplicated).
std::vector<Eigen::Vector2d> ConvexHull2d(std::vector<Eigen::Vector2d> points);

// True when `p` is inside or on the boundary of the counter-clockwise convex
// polygon `hull` (fewer than 3 vertices: false).
bool InsideConvexPolygon(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p);

}  // namespace graspd

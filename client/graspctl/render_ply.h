#pragma once
// The plan as a coloured cloud for a 3-D viewer: the scene's finite points
// (dimmed), those inside an object's collision box in that object's colour,
// and each grasp as marker points: both jaws (from the fingertips back along
// the approach over the finger depth) in red and the approach line (0.1 m
// towards the grasp centre) in yellow. Unorganized, in the response frame.

#include <string>

#include "core/cloud/point_cloud.h"
#include "core/common/result.h"
#include "graspd/v1/grasp_planning_service.pb.h"

namespace graspd::graspctl {

struct PlyMarkerOptions {
  double finger_depth_m = 0.04;
  double approach_length_m = 0.1;
  double marker_spacing_m = 0.002;
};

PointCloud AnnotatedCloud(const PointCloud* cloud, const graspd::v1::PlanGraspsResponse& response,
                          const PlyMarkerOptions& options = {});

// AnnotatedCloud written as binary PLY; INVALID_ARGUMENT (field = path) on failure.
MaybeError WritePlanPly(const std::string& path, const PointCloud* cloud,
                        const graspd::v1::PlanGraspsResponse& response,
                        const PlyMarkerOptions& options = {});

inline constexpr Rgb kJawMarkerColor{255, 0, 0};
inline constexpr Rgb kApproachMarkerColor{255, 230, 0};

}  // namespace graspd::graspctl

#pragma once
// Draws a plan over its cloud. Organized clouds get an image view: each pixel
// the point's colour (or its depth, shaded, when the cloud has none), every
// object's collision box as its projected edges, every grasp as its jaw
// rectangle (thick jaws, thin connecting edges) in the object's colour. The
// pinhole intrinsics are fitted to the organized cloud itself. Unorganized
// clouds, and plans without a cloud (--scene), get a top view onto the
// support plane (or onto the frame's x-z plane without one).

#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "core/cloud/point_cloud.h"
#include "core/common/result.h"
#include "graspd/v1/grasp_planning_service.pb.h"

namespace graspd::graspctl {

struct PinholeFit {
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  double rms_px = 0;  // residual of the fit
};

// Least-squares u = fx x/z + cx, v = fy y/z + cy over the finite points;
// std::nullopt for an unorganized cloud or one without enough spread.
std::optional<PinholeFit> FitPinhole(const PointCloud& cloud);

struct RenderOptions {
  double jaw_length_m = 0.02;  // finger width drawn along the grasp's y axis
  int top_view_px = 800;
};

// 8-bit BGR image.
cv::Mat RenderPlan(const PointCloud* cloud, const graspd::v1::PlanGraspsResponse& response,
                   const RenderOptions& options = {});

// Renders and writes a PNG; INVALID_ARGUMENT (field = path) when it cannot be written.
MaybeError WritePlanPng(const std::string& path, const PointCloud* cloud,
                        const graspd::v1::PlanGraspsResponse& response,
                        const RenderOptions& options = {});

// The colour (BGR) objects with this id are drawn in, in both PNG and PLY.
cv::Scalar ObjectColor(std::uint32_t object_id);

}  // namespace graspd::graspctl

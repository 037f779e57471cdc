#pragma once
// The top view of a plan: points, box footprints and jaw rectangles
// orthographically projected onto the support plane (seen from the side its
// normal points to), or onto the frame's x-z plane when there is none.
// Internal to render_png.

#include <opencv2/core.hpp>

#include "client/graspctl/render_png.h"

namespace graspd::graspctl {

cv::Mat RenderTopView(const PointCloud* cloud, const graspd::v1::PlanGraspsResponse& response,
                      const RenderOptions& options);

}  // namespace graspd::graspctl

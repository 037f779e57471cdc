// MakeAnalyticDepthPlanner: grasp maps from geometry (analytic_maps.h), no network.
#include <chrono>

#include <opencv2/imgproc.hpp>

#include "core/generative/analytic_maps.h"
#include "core/generative/depth_checks.h"
#include "core/generative/depth_cv.h"
#include "core/generative/depth_grasp_planner.h"
#include "core/generative/map_grasps.h"
#include "core/generative/mat_map_view.h"
#include "core/generative/plan_region.h"

namespace graspd {
namespace {

using namespace generative_internal;

class AnalyticDepthPlanner final : public DepthGraspPlanner {
 public:
  const std::string& name() const override { return name_; }

  Result<DepthPlanResult> Plan(const DepthPlanRequest& request,
                               const StopToken& stop) const override {
    try {
      return PlanUnchecked(request, stop);
    } catch (const cv::Exception& e) {
      return Error{ErrorCode::kInternal, "", std::string("OpenCV: ") + e.what()};
    }
  }

 private:
  Result<DepthPlanResult> PlanUnchecked(const DepthPlanRequest& request,
                                        const StopToken& stop) const {
    if (MaybeError e = ValidateDepthPlanRequest(request, false)) return *e;
    DepthPlanResult result;
    StageClock clock(result.timings);
    const PlanRegion region = ChoosePlanRegion(request, RegionPolicy{});
    const cv::Mat depth = InpaintDepthHoles(DepthMat(*request.depth)(ToRect(region.crop)));
    clock.Lap("preprocess");
    if (MaybeError e = stop.Check("maps")) return *e;

    clock.Restart();
    AnalyticMapOptions options;
    // The gripper's widest opening in pixels at the scene's median depth.
    const double z = cv::mean(depth)[0];
    options.max_width_px = request.gripper.max_opening_m * request.intrinsics.fx_px / z;
    const ImageBox& c = region.crop;
    options.image_edges =
        (c.x == 0 ? kLeftEdge : 0) | (c.y == 0 ? kTopEdge : 0) |
        (c.x + c.width == static_cast<int>(request.depth->width_px) ? kRightEdge : 0) |
        (c.y + c.height == static_cast<int>(request.depth->height_px) ? kBottomEdge : 0);
    const AnalyticMaps maps = ComputeAnalyticMaps(depth, options);
    cv::Mat quality;
    cv::GaussianBlur(maps.quality, quality, cv::Size(0, 0), 2.0, 2.0, cv::BORDER_REPLICATE);
    clock.Lap("maps");
    if (MaybeError e = stop.Check("peaks")) return *e;

    clock.Restart();
    MapGraspOptions grasp_options;
    grasp_options.peaks.min_distance_px = 10;
    grasp_options.peaks.threshold = 0.05f;
    grasp_options.peaks.exclude_border_px = 2;
    grasp_options.jaw_length_ratio = options.jaw_ratio;
    result.grasps_C =
        GraspsFromMaps(GraspMapsView{ViewOfFloatMat(quality), ViewOfFloatMat(maps.angle_rad),
                                     ViewOfFloatMat(maps.width_px)},
                       region, request, grasp_options, name_, &result.reason);
    clock.Lap("peaks");
    return result;
  }

  std::string name_ = "analytic_depth";
};

}  // namespace

std::unique_ptr<DepthGraspPlanner> MakeAnalyticDepthPlanner() {
  return std::make_unique<AnalyticDepthPlanner>();
}

}  // namespace graspd

#include "core/generative/cornell_eval.h"

#include <algorithm>
#include <chrono>
#include <map>

#include "core/generative/cornell_sample.h"

namespace graspd {

Result<CornellEvalReport> EvaluateOnCornell(const DepthGraspPlanner& planner,
                                            const std::string& dir,
                                            const CornellEvalOptions& options) {
  Result<std::vector<std::string>> ids = ListCornellSamples(dir);
  if (!ids.ok()) return ids.error();
  if (options.max_samples > 0 && ids->size() > options.max_samples)
    ids->resize(options.max_samples);
  if (options.protocol == CornellProtocol::kCrop && options.crop_size_px < 8) {
    return InvalidArgument("crop_size_px", "must be >= 8");
  }
  CornellEvalReport report;
  report.planner = planner.name();
  std::map<std::string, double> stage_sum;
  std::vector<std::string> stage_order;
  std::vector<double> times;
  for (const std::string& id : *ids) {
    Result<CornellSample> sample = LoadCornellSample(dir, id);
    if (!sample.ok()) return sample.error();
    DepthPlanRequest request = DepthPlanRequestFor(sample->images);
    request.max_grasps = 1;
    // Cornell has no gripper: do not drop grasps for their width.
    request.gripper.max_opening_m = 10.0;
    if (options.protocol == CornellProtocol::kCrop) {
      request.crop_center_px = MeanOfVertices(sample->positives);
      request.crop_size_px = options.crop_size_px;
    } else {
      request.target_box = ImageBox{0, 0, static_cast<int>(request.depth->width_px),
                                    static_cast<int>(request.depth->height_px)};
    }
    const auto start = std::chrono::steady_clock::now();
    Result<DepthPlanResult> planned = planner.Plan(request);
    const double ms = MillisecondsSince(start);
    if (!planned.ok()) {
      Error e = planned.error();
      e.message = id + ": " + e.message;
      return e;
    }
    CornellSampleScore score;
    score.id = id;
    score.plan_ms = ms;
    if (!planned->grasps_C.empty() && planned->grasps_C.front().image_grasp) {
      score.planned = true;
      score.best = *planned->grasps_C.front().image_grasp;
      score.correct = MatchesAnyRectangle(RectangleFromImageGrasp(score.best), sample->positives,
                                          options.metric);
    }
    for (const StageTiming& t : planned->timings) {
      if (!stage_sum.count(t.stage)) stage_order.push_back(t.stage);
      stage_sum[t.stage] += t.ms;
    }
    times.push_back(ms);
    report.correct += score.correct ? 1 : 0;
    report.per_sample.push_back(score);
  }
  report.samples = report.per_sample.size();
  if (report.samples > 0) {
    const double n = static_cast<double>(report.samples);
    report.success_rate = report.correct / n;
    double sum = 0;
    for (double t : times) sum += t;
    report.mean_plan_ms = sum / n;
    std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
    report.median_plan_ms = times[times.size() / 2];
    for (const std::string& s : stage_order) report.mean_stage_ms.push_back({s, stage_sum[s] / n});
  }
  return report;
}

}  // namespace graspd

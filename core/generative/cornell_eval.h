#pragma once
// Scores a depth planner on Cornell samples with the rectangle metric: the
// planner's best grasp per sample is correct when it matches any positive
// rectangle. Protocols: kCrop — the square crop_size_px crop centred on the
// mean of the ground-truth vertices (shifted inside the image), the usual
// protocol; kFull — the whole image. Thread-compatible (one call at a time per
// planner is not required; the planner itself is thread-safe).

#include <cstddef>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/common/stage_timing.h"
#include "core/generative/depth_grasp_planner.h"
#include "core/generative/rectangle_metric.h"

namespace graspd {

enum class CornellProtocol { kCrop, kFull };

struct CornellEvalOptions {
  CornellProtocol protocol = CornellProtocol::kCrop;
  int crop_size_px = 224;
  RectangleMetricOptions metric;
  std::size_t max_samples = 0;  // 0 = all in the folder
};

struct CornellSampleScore {
  std::string id;
  bool correct = false;
  bool planned = false;  // a grasp came back
  ImageGrasp best;       // when planned
  double plan_ms = 0;
};

struct CornellEvalReport {
  std::string planner;
  std::size_t samples = 0, correct = 0;
  double success_rate = 0;
  double mean_plan_ms = 0, median_plan_ms = 0;
  std::vector<StageTiming> mean_stage_ms;  // per stage, over the samples
  std::vector<CornellSampleScore> per_sample;
};

// NOT_FOUND naming "cornell.dir" for a folder without samples; the first
// sample that cannot be read or planned on is returned as its error.
Result<CornellEvalReport> EvaluateOnCornell(const DepthGraspPlanner& planner,
                                            const std::string& dir,
                                            const CornellEvalOptions& options = {});

}  // namespace graspd

#pragma once
// Session outcomes → graspd.v1 responses. Thread-safe (pure functions).

#include "core/pipelines/demonstration/demonstration_analyzer.h"
#include "core/pipelines/demonstration/demonstration_pipeline.h"
#include "graspd/v1/demonstration_service.pb.h"

namespace graspd::server {

void FillProgress(const ProcessedFrame& frame, const SessionSetup& setup,
                  v1::DemonstrationProgress& out);

// Per part: model points (packed float32 x y z, frame_id = part name), counts,
// equalized maps, trajectory, finger summaries; the fingertip trajectories.
void FillResult(const DemonstrationResult& result, const SessionSetup& setup,
                v1::DemonstrationResult& out);

}  // namespace graspd::server

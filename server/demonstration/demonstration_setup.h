#pragma once
// The validated, converted set-up of one demonstration session: the marker
// tracker (marker source), each part's sampled model points and marker
// transform, the glove, and the analyzer configuration. Converting reads and
// samples the meshes, so it is CPU work (run it on a worker).
// Errors name the proto field: INVALID_ARGUMENT "setup.parts[1].mesh.line 7",
// "setup.glove.marker_id", ...; RESOURCE_EXHAUSTED for the limits.
// Thread-safe (pure function).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/pipelines/demonstration/demonstration_pipeline.h"
#include "graspd/v1/demonstration_service.pb.h"

namespace graspd::server {

Result<SessionSetup> ConvertDemonstrationSetup(const v1::DemonstrationSetup& setup,
                                               const DemonstrationLimits& limits);

}  // namespace graspd::server

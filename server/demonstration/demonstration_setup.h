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
#include "core/demonstration/demonstration_analyzer.h"
#include "core/markers/aruco_marker_tracker.h"
#include "graspd/v1/demonstration_service.pb.h"
#include "server/demonstration/demonstration_limits.h"

namespace graspd::server {

enum class PoseSourceKind { kMarkers, kMocap };

struct SessionPart {
  std::string name;
  int marker_id = 0;
  Pose X_MP = Pose::Identity();       // part P in its marker M
  std::vector<Eigen::Vector3f> p_PM;  // model points, part frame, m
  double surface_area_m2 = 0.0;
};

struct SessionGlove {
  int marker_id = 0;
  Pose X_MG = Pose::Identity();  // glove G in its marker M
  std::vector<std::string> finger_names;
};

struct SessionSetup {
  std::string frame_id = "camera";
  PoseSourceKind source = PoseSourceKind::kMarkers;
  std::optional<ArucoMarkerTracker> tracker;  // kMarkers only
  std::vector<SessionPart> parts;
  std::optional<SessionGlove> glove;
  DemonstrationConfig config;
};

Result<SessionSetup> ConvertDemonstrationSetup(const v1::DemonstrationSetup& setup,
                                               const DemonstrationLimits& limits);

}  // namespace graspd::server

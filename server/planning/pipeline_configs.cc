#include "server/planning/pipeline_configs.h"

namespace graspd::server {

DetectionPlannerConfig DetectionConfigFrom(const ServerConfig& config) {
  DetectionPlannerConfig detection;
  detection.segmentation = config.segmentation;
  detection.antipodal = config.antipodal;
  detection.threads = config.segmentation_threads;
  return detection;
}

}  // namespace graspd::server

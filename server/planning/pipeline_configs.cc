#include "server/planning/pipeline_configs.h"

namespace graspd::server {

DetectionPlannerConfig DetectionConfigFrom(const ServerConfig& config) {
  DetectionPlannerConfig detection;
  detection.segmentation = config.segmentation;
  detection.antipodal = config.antipodal;
  detection.threads = config.segmentation_threads;
  return detection;
}

CaptureOptions CaptureOptionsFrom(const ServerConfig& config) {
  const CaptureConfig& capture = config.capture;
  CaptureOptions options;
  options.cleaning.knn_k = static_cast<int>(capture.default_knn_k);
  options.cleaning.knn_epsilon_m = capture.default_knn_epsilon_m;
  options.cleaning.plane_distance_m = capture.default_plane_distance_m;
  options.views.view_count = static_cast<int>(capture.default_view_count);
  options.views.max_grasps_per_view = static_cast<int>(capture.default_max_grasps_per_view);
  return options;
}

}  // namespace graspd::server

#include "server/config/config_sections.h"

#include <algorithm>
#include <array>
#include <string>
#include <string_view>

namespace graspd::server {
namespace {

MaybeError AtLeast(std::int64_t value, std::int64_t min, const char* key) {
  if (value >= min) return std::nullopt;
  return InvalidArgument(key, std::string("must be at least ")
                                  .append(std::to_string(min))
                                  .append(" (got ")
                                  .append(std::to_string(value))
                                  .append(")"));
}

// `e` with its field moved under `section` (a validator naming the bare member).
MaybeError InSection(MaybeError e, const char* section) {
  if (e) e->field = std::string(section).append(".").append(e->field);
  return e;
}

// host:port with a port in 0..65535 (gRPC would silently wrap a larger one);
// "unix:" addresses pass through.
MaybeError ValidateListenAddress(const std::string& address, const char* key) {
  if (address.starts_with("unix:")) return std::nullopt;
  const std::size_t colon = address.rfind(':');
  const std::string port = colon == std::string::npos ? "" : address.substr(colon + 1);
  const bool digits =
      !port.empty() && port.size() <= 5 &&
      std::all_of(port.begin(), port.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
  if (colon == 0 || !digits || std::stoi(port) > 65535) {
    return InvalidArgument(key, std::string("expected host:port with a port in 0..65535, got '")
                                    .append(address)
                                    .append("'"));
  }
  return std::nullopt;
}

MaybeError CheckTopLevel(const ServerConfig& c) {
  if (auto e = ValidateListenAddress(c.listen_address, "listen_address")) return e;
  const std::array<std::pair<std::int64_t, std::pair<std::int64_t, const char*>>, 10> bounds = {{
      {c.worker_threads, {0, "worker_threads"}},
      {c.queue_capacity, {1, "queue_capacity"}},
      {c.max_message_bytes, {1024, "max_message_bytes"}},
      {c.keepalive_time_ms, {1, "keepalive_time_ms"}},
      {c.keepalive_timeout_ms, {1, "keepalive_timeout_ms"}},
      {c.drain_timeout_ms, {0, "drain_timeout_ms"}},
      {c.upload_chunk_max_bytes, {1, "upload_chunk_max_bytes"}},
      {c.default_max_grasps, {1, "default_max_grasps"}},
      {c.default_max_objects, {1, "default_max_objects"}},
      {c.segmentation_threads, {1, "segmentation_threads"}},
  }};
  for (const auto& [value, bound] : bounds) {
    if (auto e = AtLeast(value, bound.first, bound.second)) return e;
  }
  if (c.max_message_bytes > std::int64_t{2'000'000'000}) {
    return InvalidArgument("max_message_bytes", "must fit in 32 bits (at most 2000000000)");
  }
  constexpr std::array<std::string_view, 7> kLevels = {"trace", "debug",    "info", "warn",
                                                       "error", "critical", "off"};
  if (std::find(kLevels.begin(), kLevels.end(), c.log_level) == kLevels.end()) {
    return InvalidArgument("log_level", std::string("unknown level '")
                                            .append(c.log_level)
                                            .append("' (trace, debug, info, warn, error, "
                                                    "critical, off)"));
  }
  return std::nullopt;
}

MaybeError CheckSceneStore(const ServerConfig& c) {
  if (auto e = AtLeast(c.scene_store.max_scenes, 0, "scene_store.max_scenes")) return e;
  if (auto e = AtLeast(c.scene_store.max_total_bytes, 0, "scene_store.max_total_bytes")) return e;
  if (auto e = AtLeast(c.scene_store.max_bytes_per_client, 0, "scene_store.max_bytes_per_client"))
    return e;
  if (auto e = AtLeast(c.scene_store.ttl_s, 0, "scene_store.ttl_s")) return e;
  return AtLeast(c.scene_store.max_scene_bytes, 1, "scene_store.max_scene_bytes");
}

MaybeError CheckLimits(const ServerConfig& c) {
  const ServiceLimits& l = c.limits;
  if (auto e = AtLeast(l.max_concurrent_streams, 1, "limits.max_concurrent_streams")) return e;
  if (auto e = AtLeast(l.max_sessions, 1, "limits.max_sessions")) return e;
  if (auto e = AtLeast(l.session_idle_timeout_ms, 100, "limits.session_idle_timeout_ms")) return e;
  if (auto e = AtLeast(l.max_in_flight_per_client, 1, "limits.max_in_flight_per_client")) return e;
  if (auto e = AtLeast(l.max_decoded_points, 1, "limits.max_decoded_points")) return e;
  if (auto e = AtLeast(l.max_decoded_pixels, 1, "limits.max_decoded_pixels")) return e;
  return AtLeast(l.max_decoded_bytes_in_flight, 1, "limits.max_decoded_bytes_in_flight");
}

MaybeError CheckDetector(const ServerConfig& c) {
  if (auto e = ValidateDetectorConfig(c.detector)) return e;  // names detector.<member>
  if (!c.detector.model_path.empty() && c.detector.names_path.empty()) {
    return InvalidArgument("detector.names_path", "required when detector.model_path is set");
  }
  return std::nullopt;
}

MaybeError CheckTls(const ServerConfig& c) {
  if (c.tls.cert_file.empty() != c.tls.key_file.empty()) {
    return InvalidArgument(c.tls.cert_file.empty() ? "tls.cert_file" : "tls.key_file",
                           "tls.cert_file and tls.key_file are set together");
  }
  if (!c.tls.client_ca_file.empty() && c.tls.cert_file.empty()) {
    return InvalidArgument("tls.client_ca_file", "mutual TLS needs tls.cert_file and tls.key_file");
  }
  return std::nullopt;
}

MaybeError CheckMetrics(const ServerConfig& c) {
  if (c.metrics.listen_address.empty()) return std::nullopt;  // no metrics endpoint
  return ValidateListenAddress(c.metrics.listen_address, "metrics.listen_address");
}

}  // namespace

const std::vector<ConfigSectionCheck>& ConfigSectionChecks() {
  static const std::vector<ConfigSectionCheck> kChecks = {
      {"", CheckTopLevel},
      {"scene_store", CheckSceneStore},
      {"limits", CheckLimits},
      {"default_gripper",
       [](const ServerConfig& c) { return ValidateGripper(c.default_gripper, "default_gripper"); }},
      {"demonstration",
       [](const ServerConfig& c) { return ValidateDemonstrationLimits(c.demonstration); }},
      {"capture", [](const ServerConfig& c) { return ValidateCaptureConfig(c.capture); }},
      {"robot", [](const ServerConfig& c) { return ValidateRobotServiceConfig(c.robot); }},
      {"planner",
       [](const ServerConfig& c) {
         return InSection(ValidateTabletopConfig(c.planner), "planner");
       }},
      {"detector", CheckDetector},
      {"segmentation",
       [](const ServerConfig& c) { return ValidateSegmentationConfig(c.segmentation); }},
      {"antipodal",
       [](const ServerConfig& c) {
         return InSection(ValidateAntipodalSamplerConfig(c.antipodal), "antipodal");
       }},
      {"object_model",
       [](const ServerConfig& c) {
         return InSection(ValidateObjectModelConfig(c.object_model), "object_model");
       }},
      {"generative",
       [](const ServerConfig& c) { return ValidateGenerativeModelSpec(c.generative); }},
      {"tracking",
       [](const ServerConfig& c) {
         return InSection(ValidateGraspTrackerConfig(c.tracking), "tracking");
       }},
      {"tls", CheckTls},
      {"auth", nullptr},  // tokens_file: read and checked by GraspdServer::Start
      {"metrics", CheckMetrics},
  };
  return kChecks;
}

}  // namespace graspd::server

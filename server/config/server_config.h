#pragma once
// The one typed configuration of the graspd server. Every member has a
// documented default; a YAML file (--config) and command-line flags override
// them (see config_loader.h). A member's config key is its path here
// ("planner.voxel_size_m", "default_max_grasps"). Plain value type, no
// thread-safety concerns.

#include <cstdint>
#include <string>

#include "core/antipodal/antipodal_grasp_sampler.h"
#include "core/common/result.h"
#include "core/detection/object_detector.h"
#include "core/generative/depth_grasp_planner.h"
#include "core/grasp/gripper.h"
#include "core/object_segmentation/object_segmenter.h"
#include "core/pipelines/demonstration/demonstration_limits.h"
#include "core/pipelines/tabletop/tabletop_pipeline.h"
#include "core/registration/object_model_builder.h"
#include "core/tracking/grasp_tracker.h"
#include "server/config/capture_config.h"
#include "server/config/robot_config.h"

namespace graspd::server {

enum class LogFormat { kText, kJson };

// Uploaded scenes (server/scenes): each belongs to the client that uploaded it.
struct SceneStoreLimits {
  std::int64_t max_scenes = 64;                     // stored + uploading
  std::int64_t max_total_bytes = 1024LL << 20;      // all scenes together (1 GiB)
  std::int64_t max_scene_bytes = 256LL << 20;       // one upload's declared size (256 MiB)
  std::int64_t max_bytes_per_client = 512LL << 20;  // one client's scenes + uploads (512 MiB)
  std::int64_t ttl_s = 3600;                        // a scene is dropped this long after its
                                                    // upload completed; 0 = kept until deleted
};

// TLS on the listening port (server/security). No cert_file = plaintext.
struct TlsServerConfig {
  std::string cert_file;       // PEM certificate chain the server presents
  std::string key_file;        // PEM private key of cert_file
  std::string client_ca_file;  // PEM CA bundle; set = mutual TLS: client certificates required
};

// Per-client bearer tokens (server/security). No tokens_file = no token checks.
// The file names each client, its token and its roles (server/security/token_file.h).
struct AuthConfig {
  std::string tokens_file;
};

// Prometheus metrics (server/metrics). No listen_address = no metrics endpoint.
struct MetricsConfig {
  std::string listen_address;  // host:port serving /metrics over HTTP, e.g. "0.0.0.0:9464"
};

// Limits that keep one client from starving the others (server/limits), keys limits.*.
struct ServiceLimits {
  int max_concurrent_streams = 64;       // open calls per HTTP/2 connection
  int max_sessions = 32;                 // open streaming sessions, all clients together
  int session_idle_timeout_ms = 60'000;  // a session silent this long is ended
  int max_in_flight_per_client = 16;     // calls at once per client (token name, else peer IP)
  // Decoding (checked from headers before anything is decoded; RESOURCE_EXHAUSTED naming the key).
  std::int64_t max_decoded_points = 1LL << 24;              // declared points of one cloud file
  std::int64_t max_decoded_pixels = 1LL << 24;              // width*height of one image
  std::int64_t max_decoded_bytes_in_flight = 1024LL << 20;  // being decoded, all calls (1 GiB)
};

struct ServerConfig {
  // host:port; port 0 picks a free port. Loopback by default: robot control on a
  // network address needs TLS + tokens or insecure_robot_control (docs/security.md).
  std::string listen_address = "127.0.0.1:50051";
  int worker_threads = 0;                       // planning threads; 0 = hardware concurrency
  int queue_capacity = 16;                      // requests waiting for a worker
  std::int64_t max_message_bytes = 64LL << 20;  // receive and send limit per message (64 MiB)
  int keepalive_time_ms = 30'000;               // server pings an idle connection this often
  int keepalive_timeout_ms = 10'000;            // and drops it when no ack comes in time
  bool keepalive_permit_without_calls = true;   // clients may ping without open calls
  int drain_timeout_ms = 5'000;                 // on shutdown, in-flight calls get this long
  SceneStoreLimits scene_store;
  std::int64_t upload_chunk_max_bytes = 1LL << 20;  // per UploadScene chunk (1 MiB)
  LogFormat log_format = LogFormat::kText;
  std::string log_level = "info";          // trace, debug, info, warn, error, critical, off
  std::uint32_t default_max_grasps = 16;   // when a request's PlanLimits.max_grasps is 0
  std::uint32_t default_max_objects = 64;  // when a request's PlanLimits.max_objects is 0
  Gripper default_gripper;                 // members a request leaves at 0
  TabletopPlannerConfig planner;           // pipeline A parameters
  DemonstrationLimits demonstration;       // per AnalyzeDemonstration session
  CaptureConfig capture;                   // ReconstructCapture limits and defaults
  RobotServiceConfig robot;                // attached bridges, heartbeats
  // Pipeline B. No detector.model_path = no detector: class targets get FAILED_PRECONDITION.
  DetectorConfig detector;
  std::string segmentation_table;  // class → method YAML; "" = the built-in COCO table
  int segmentation_threads = 2;    // objects segmented in parallel per request
  SegmentationConfig segmentation;
  AntipodalSamplerConfig antipodal;
  ObjectModelConfig object_model;  // BuildObjectModel defaults
  // Pipeline C. No generative.model_dir = the analytic depth planner.
  GenerativeModelSpec generative;
  GraspTrackerConfig tracking;  // TrackGrasp defaults
  TlsServerConfig tls;
  AuthConfig auth;
  // RobotService on a non-loopback listen_address without TLS and tokens: refused
  // at start-up unless this is true (then logged as a warning on every start).
  bool insecure_robot_control = false;
  MetricsConfig metrics;
  ServiceLimits limits;
};

// Worker threads actually started (resolves 0 to the hardware concurrency).
int EffectiveWorkerThreads(const ServerConfig& config);

// Runs every section's check (config_sections.h): the first INVALID_ARGUMENT,
// its field the full config key (e.g. "segmentation.plane_distance_m"), for a
// value the server cannot run with. File paths are checked when the server
// starts (GraspdServer::Start).
MaybeError ValidateServerConfig(const ServerConfig& config);

const char* LogFormatName(LogFormat format);

}  // namespace graspd::server

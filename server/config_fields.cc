#include "server/config_fields.h"

namespace graspd::server {

#define GRASPD_CONFIG_FIELD(key, member, help)                             \
  ConfigField {                                                            \
    key, help, [](ServerConfig& c) -> ConfigFieldRef { return &c.member; } \
  }

const std::vector<ConfigField>& ConfigFields() {
  static const std::vector<ConfigField> kFields = {
      GRASPD_CONFIG_FIELD("listen_address", listen_address,
                          "host:port to listen on; port 0 picks a free port"),
      GRASPD_CONFIG_FIELD("worker_threads", worker_threads,
                          "planning worker threads; 0 = hardware concurrency"),
      GRASPD_CONFIG_FIELD("queue_capacity", queue_capacity,
                          "planning requests that may wait for a worker; more are refused "
                          "with RESOURCE_EXHAUSTED"),
      GRASPD_CONFIG_FIELD("max_message_bytes", max_message_bytes,
                          "largest gRPC message received or sent, bytes"),
      GRASPD_CONFIG_FIELD("keepalive.time_ms", keepalive_time_ms,
                          "keepalive ping interval on idle connections, ms"),
      GRASPD_CONFIG_FIELD("keepalive.timeout_ms", keepalive_timeout_ms,
                          "a connection whose ping is not acknowledged within this is closed, ms"),
      GRASPD_CONFIG_FIELD("keepalive.permit_without_calls", keepalive_permit_without_calls,
                          "allow keepalive pings on connections without open calls"),
      GRASPD_CONFIG_FIELD("drain_timeout_ms", drain_timeout_ms,
                          "on SIGTERM/SIGINT, in-flight calls get this long before they are "
                          "cancelled, ms"),
      GRASPD_CONFIG_FIELD("scene_store.max_scenes", scene_store.max_scenes,
                          "uploaded scenes kept (uploads in progress count)"),
      GRASPD_CONFIG_FIELD("scene_store.max_total_bytes", scene_store.max_total_bytes,
                          "bytes all uploaded scenes may hold together"),
      GRASPD_CONFIG_FIELD("scene_store.max_scene_bytes", scene_store.max_scene_bytes,
                          "largest declared size of one upload, bytes"),
      GRASPD_CONFIG_FIELD("upload_chunk_max_bytes", upload_chunk_max_bytes,
                          "largest UploadScene chunk, bytes"),
      GRASPD_CONFIG_FIELD("log.format", log_format, "log lines as text or json"),
      GRASPD_CONFIG_FIELD("log.level", log_level,
                          "trace, debug, info, warn, error, critical or off"),
      GRASPD_CONFIG_FIELD("limits.max_grasps", default_max_grasps,
                          "grasps returned when a request leaves limits.max_grasps at 0"),
      GRASPD_CONFIG_FIELD("limits.max_objects", default_max_objects,
                          "objects returned when a request leaves limits.max_objects at 0"),
      GRASPD_CONFIG_FIELD("default_gripper.name", default_gripper.name, "gripper name"),
      GRASPD_CONFIG_FIELD("default_gripper.max_opening_m", default_gripper.max_opening_m,
                          "widest stroke between the fingertips, m"),
      GRASPD_CONFIG_FIELD("default_gripper.min_opening_m", default_gripper.min_opening_m,
                          "narrowest stroke, m"),
      GRASPD_CONFIG_FIELD("default_gripper.finger_depth_m", default_gripper.finger_depth_m,
                          "finger length along the approach, m"),
      GRASPD_CONFIG_FIELD("default_gripper.finger_width_m", default_gripper.finger_width_m,
                          "finger extent along the grasp y axis, m"),
      GRASPD_CONFIG_FIELD("default_gripper.finger_thickness_m", default_gripper.finger_thickness_m,
                          "finger extent along the closing axis, m"),
      GRASPD_CONFIG_FIELD("default_gripper.opening_margin_m", default_gripper.opening_margin_m,
                          "added to the object's extent across the jaws, m"),
      GRASPD_CONFIG_FIELD("default_gripper.max_force_n", default_gripper.max_force_n,
                          "closing force limit, N"),
      GRASPD_CONFIG_FIELD("demonstration.max_mesh_bytes", demonstration.max_mesh_bytes,
                          "largest mesh file of one part, bytes"),
      GRASPD_CONFIG_FIELD("demonstration.max_frame_bytes", demonstration.max_frame_bytes,
                          "largest PNG/JPEG frame, bytes"),
      GRASPD_CONFIG_FIELD("demonstration.max_frames", demonstration.max_frames,
                          "frames (or pose sets) per session"),
      GRASPD_CONFIG_FIELD("demonstration.max_parts", demonstration.max_parts, "parts per session"),
      GRASPD_CONFIG_FIELD("demonstration.max_fingers", demonstration.max_fingers,
                          "glove fingertips per sample"),
      GRASPD_CONFIG_FIELD("demonstration.max_points_per_part", demonstration.max_points_per_part,
                          "model points a part's mesh may be sampled to"),
      GRASPD_CONFIG_FIELD(
          "demonstration.default_points_per_part", demonstration.default_points_per_part,
          "model points per part when the set-up asks for neither count nor density"),
      GRASPD_CONFIG_FIELD("demonstration.max_pending_frames", demonstration.max_pending_frames,
                          "frames that may wait for a later glove sample"),
      GRASPD_CONFIG_FIELD("planner.voxel_size_m", planner.voxel_size_m,
                          "voxel downsampling edge, m; 0 disables downsampling"),
      GRASPD_CONFIG_FIELD("planner.plane_distance_m", planner.plane_distance_m,
                          "RANSAC support-plane inlier threshold, m"),
      GRASPD_CONFIG_FIELD("planner.plane_iterations", planner.plane_iterations,
                          "RANSAC plane hypotheses"),
      GRASPD_CONFIG_FIELD("planner.plane_max_tilt_deg", planner.plane_max_tilt_deg,
                          "with a gravity axis: largest tilt of the plane normal from it, deg"),
      GRASPD_CONFIG_FIELD("planner.cluster_tolerance_m", planner.cluster_tolerance_m,
                          "Euclidean clustering distance, m"),
      GRASPD_CONFIG_FIELD("planner.min_cluster_points", planner.min_cluster_points,
                          "smallest object, points after downsampling"),
      GRASPD_CONFIG_FIELD("planner.max_cluster_points", planner.max_cluster_points,
                          "largest object, points after downsampling"),
      GRASPD_CONFIG_FIELD("planner.min_object_height_m", planner.min_object_height_m,
                          "objects must rise at least this far above the plane, m"),
      GRASPD_CONFIG_FIELD("planner.max_object_height_m", planner.max_object_height_m,
                          "taller clusters are not tabletop objects, m"),
      GRASPD_CONFIG_FIELD("planner.object_clearance_m", planner.object_clearance_m,
                          "points closer than this to the plane belong to it, m"),
      GRASPD_CONFIG_FIELD("planner.box_margin_m", planner.box_margin_m,
                          "added on every side of a collision box, m"),
      GRASPD_CONFIG_FIELD("planner.seed", planner.seed,
                          "RANSAC seed; fixed for reproducible answers"),
  };
  return kFields;
}

#undef GRASPD_CONFIG_FIELD

std::string FlagNameForKey(const std::string& key) {
  std::string flag = "--" + key;
  for (char& c : flag) {
    if (c == '.' || c == '_') c = '-';
  }
  return flag;
}

void CopyConfigField(const ConfigField& field, ServerConfig& src, ServerConfig& dst) {
  ConfigFieldRef from = field.ref(src);
  std::visit(
      [&from](auto* to) {
        using Pointer = decltype(to);
        *to = *std::get<Pointer>(from);
      },
      field.ref(dst));
}

}  // namespace graspd::server

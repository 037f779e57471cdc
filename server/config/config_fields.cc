#include "server/config/config_fields.h"

namespace graspd::server {

// The key is the member's path spelled out, so the two cannot differ.
#define GRASPD_CONFIG_FIELD(member, help)                                       \
  ConfigField {                                                                 \
#member, help, [](ServerConfig & c) -> ConfigFieldRef { return &c.member; } \
  }

const std::vector<ConfigField>& ConfigFields() {
  static const std::vector<ConfigField> kFields = {
      GRASPD_CONFIG_FIELD(listen_address, "host:port to listen on; port 0 picks a free port"),
      GRASPD_CONFIG_FIELD(worker_threads, "planning worker threads; 0 = hardware concurrency"),
      GRASPD_CONFIG_FIELD(queue_capacity,
                          "planning requests that may wait for a worker; more are refused "
                          "with RESOURCE_EXHAUSTED"),
      GRASPD_CONFIG_FIELD(max_message_bytes, "largest gRPC message received or sent, bytes"),
      GRASPD_CONFIG_FIELD(keepalive_time_ms, "keepalive ping interval on idle connections, ms"),
      GRASPD_CONFIG_FIELD(keepalive_timeout_ms,
                          "a connection whose ping is not acknowledged within this is closed, ms"),
      GRASPD_CONFIG_FIELD(keepalive_permit_without_calls,
                          "allow keepalive pings on connections without open calls"),
      GRASPD_CONFIG_FIELD(drain_timeout_ms,
                          "on SIGTERM/SIGINT, in-flight calls get this long before they are "
                          "cancelled, ms"),
      GRASPD_CONFIG_FIELD(scene_store.max_scenes,
                          "uploaded scenes kept (uploads in progress count)"),
      GRASPD_CONFIG_FIELD(scene_store.max_total_bytes,
                          "bytes all uploaded scenes may hold together"),
      GRASPD_CONFIG_FIELD(scene_store.max_scene_bytes,
                          "largest declared size of one upload, bytes"),
      GRASPD_CONFIG_FIELD(scene_store.max_bytes_per_client,
                          "bytes one client's scenes and uploads may hold together"),
      GRASPD_CONFIG_FIELD(scene_store.ttl_s,
                          "an uploaded scene is dropped this long after its upload completed, s; "
                          "0 = kept until DeleteScene"),
      GRASPD_CONFIG_FIELD(upload_chunk_max_bytes, "largest UploadScene chunk, bytes"),
      GRASPD_CONFIG_FIELD(log_format, "log lines as text or json"),
      GRASPD_CONFIG_FIELD(log_level, "trace, debug, info, warn, error, critical or off"),
      GRASPD_CONFIG_FIELD(default_max_grasps,
                          "grasps returned when a request leaves its PlanLimits.max_grasps at 0"),
      GRASPD_CONFIG_FIELD(default_max_objects,
                          "objects returned when a request leaves its PlanLimits.max_objects at 0"),
      GRASPD_CONFIG_FIELD(default_gripper.name, "gripper name"),
      GRASPD_CONFIG_FIELD(default_gripper.max_opening_m, "widest stroke between the fingertips, m"),
      GRASPD_CONFIG_FIELD(default_gripper.min_opening_m, "narrowest stroke, m"),
      GRASPD_CONFIG_FIELD(default_gripper.finger_depth_m, "finger length along the approach, m"),
      GRASPD_CONFIG_FIELD(default_gripper.finger_width_m,
                          "finger extent along the grasp y axis, m"),
      GRASPD_CONFIG_FIELD(default_gripper.finger_thickness_m,
                          "finger extent along the closing axis, m"),
      GRASPD_CONFIG_FIELD(default_gripper.opening_margin_m,
                          "added to the object's extent across the jaws, m"),
      GRASPD_CONFIG_FIELD(default_gripper.max_force_n, "closing force limit, N"),
      GRASPD_CONFIG_FIELD(demonstration.max_mesh_bytes, "largest mesh file of one part, bytes"),
      GRASPD_CONFIG_FIELD(demonstration.max_frame_bytes, "largest PNG/JPEG frame, bytes"),
      GRASPD_CONFIG_FIELD(demonstration.max_frames, "frames (or pose sets) per session"),
      GRASPD_CONFIG_FIELD(demonstration.max_parts, "parts per session"),
      GRASPD_CONFIG_FIELD(demonstration.max_fingers, "glove fingertips per sample"),
      GRASPD_CONFIG_FIELD(demonstration.max_points_per_part,
                          "model points a part's mesh may be sampled to"),
      GRASPD_CONFIG_FIELD(
          demonstration.default_points_per_part,
          "model points per part when the set-up asks for neither count nor density"),
      GRASPD_CONFIG_FIELD(demonstration.max_pending_frames,
                          "frames that may wait for a later glove sample"),
      GRASPD_CONFIG_FIELD(demonstration.max_pending_glove_samples,
                          "glove samples buffered for frames still to come"),
      GRASPD_CONFIG_FIELD(capture.max_frames, "ReconstructCapture: frames per capture"),
      GRASPD_CONFIG_FIELD(capture.max_image_bytes,
                          "ReconstructCapture: largest encoded JPEG/PNG image, bytes"),
      GRASPD_CONFIG_FIELD(capture.max_total_bytes,
                          "ReconstructCapture: all images of one capture together, bytes"),
      GRASPD_CONFIG_FIELD(capture.max_cloud_bytes,
                          "ReconstructCapture: largest PLY of a cloud capture, bytes"),
      GRASPD_CONFIG_FIELD(capture.max_total_bytes_all_captures,
                          "ReconstructCapture: bytes all open captures may declare together"),
      GRASPD_CONFIG_FIELD(capture.default_knn_k,
                          "ReconstructCapture: outlier-test neighbours when options.knn_k is 0"),
      GRASPD_CONFIG_FIELD(capture.default_knn_epsilon_m,
                          "ReconstructCapture: drop a point whose mean neighbour distance "
                          "exceeds this, m"),
      GRASPD_CONFIG_FIELD(capture.default_plane_distance_m,
                          "ReconstructCapture: RANSAC ground-plane inlier distance, m"),
      GRASPD_CONFIG_FIELD(capture.default_view_count,
                          "ReconstructCapture: virtual views (1 top-down + the rest at 45 deg)"),
      GRASPD_CONFIG_FIELD(capture.default_max_grasps_per_view,
                          "ReconstructCapture: grasps kept per virtual view"),
      GRASPD_CONFIG_FIELD(robot.enabled,
                          "RobotService on; false = planning only (robot calls are refused "
                          "with FAILED_PRECONDITION)"),
      GRASPD_CONFIG_FIELD(robot.heartbeat_period_ms,
                          "RobotService: heartbeats to each attached bridge, ms"),
      GRASPD_CONFIG_FIELD(robot.heartbeat_timeout_ms,
                          "RobotService: a bridge silent this long is detached (and holds), ms"),
      GRASPD_CONFIG_FIELD(robot.max_robots, "RobotService: attached bridges"),
      GRASPD_CONFIG_FIELD(robot.announce_timeout_ms,
                          "RobotService: an Attach stream must announce its cell within this, ms"),
      GRASPD_CONFIG_FIELD(robot.emergency_stop_ack_timeout_ms,
                          "RobotService: EmergencyStop waits this long for the bridge's ack, ms"),
      GRASPD_CONFIG_FIELD(planner.voxel_size_m,
                          "voxel downsampling edge, m; 0 disables downsampling"),
      GRASPD_CONFIG_FIELD(planner.plane_distance_m, "RANSAC support-plane inlier threshold, m"),
      GRASPD_CONFIG_FIELD(planner.plane_iterations, "RANSAC plane hypotheses"),
      GRASPD_CONFIG_FIELD(planner.plane_max_tilt_deg,
                          "with a gravity axis: largest tilt of the plane normal from it, deg"),
      GRASPD_CONFIG_FIELD(planner.cluster_tolerance_m, "Euclidean clustering distance, m"),
      GRASPD_CONFIG_FIELD(planner.min_cluster_points, "smallest object, points after downsampling"),
      GRASPD_CONFIG_FIELD(planner.max_cluster_points, "largest object, points after downsampling"),
      GRASPD_CONFIG_FIELD(planner.min_object_height_m,
                          "objects must rise at least this far above the plane, m"),
      GRASPD_CONFIG_FIELD(planner.max_object_height_m,
                          "taller clusters are not tabletop objects, m"),
      GRASPD_CONFIG_FIELD(planner.object_clearance_m,
                          "points closer than this to the plane belong to it, m"),
      GRASPD_CONFIG_FIELD(planner.box_margin_m, "added on every side of a collision box, m"),
      GRASPD_CONFIG_FIELD(planner.seed, "RANSAC seed; fixed for reproducible answers"),
      GRASPD_CONFIG_FIELD(detector.model_path,
                          "detector network: darknet .weights or an .onnx file; empty = no "
                          "detector (class targets get FAILED_PRECONDITION)"),
      GRASPD_CONFIG_FIELD(detector.config_path,
                          "darknet .cfg of detector.model_path; empty for ONNX"),
      GRASPD_CONFIG_FIELD(detector.names_path, "detector class names, one per line"),
      GRASPD_CONFIG_FIELD(detector.input_width_px,
                          "network input width; 0 = from the .cfg (or 320)"),
      GRASPD_CONFIG_FIELD(detector.input_height_px,
                          "network input height; 0 = from the .cfg (or 320)"),
      GRASPD_CONFIG_FIELD(detector.letterbox,
                          "keep the aspect ratio (pad) instead of stretching to the input"),
      GRASPD_CONFIG_FIELD(detector.confidence_threshold, "lowest detection confidence kept"),
      GRASPD_CONFIG_FIELD(detector.nms_iou_threshold, "non-maximum suppression overlap"),
      GRASPD_CONFIG_FIELD(segmentation_table,
                          "class -> segmentation method YAML; empty = the built-in COCO table"),
      GRASPD_CONFIG_FIELD(segmentation_threads, "objects of one request segmented in parallel"),
      GRASPD_CONFIG_FIELD(segmentation.voxel_size_m,
                          "labelled clouds are downsampled to this voxel first, m; 0 = off"),
      GRASPD_CONFIG_FIELD(segmentation.plane_distance_m, "plane methods' RANSAC inlier band, m"),
      GRASPD_CONFIG_FIELD(segmentation.cylinder_distance_m, "cylinder RANSAC inlier band, m"),
      GRASPD_CONFIG_FIELD(antipodal.num_samples, "surface points tried as grasp centres"),
      GRASPD_CONFIG_FIELD(antipodal.num_orientations, "hand rotations about the surface normal"),
      GRASPD_CONFIG_FIELD(antipodal.friction_coefficient, "friction cone half-angle = atan(mu)"),
      GRASPD_CONFIG_FIELD(antipodal.min_points_in_closing_region,
                          "surface points a hand must hold between its fingers"),
      GRASPD_CONFIG_FIELD(object_model.voxel_size_m, "BuildObjectModel: model voxel, m"),
      GRASPD_CONFIG_FIELD(object_model.max_rotation_deg,
                          "BuildObjectModel: largest ICP correction accepted, deg"),
      GRASPD_CONFIG_FIELD(object_model.max_translation_m,
                          "BuildObjectModel: largest ICP correction accepted, m"),
      GRASPD_CONFIG_FIELD(object_model.max_fitness_m,
                          "BuildObjectModel: largest RMS inlier distance accepted, m"),
      GRASPD_CONFIG_FIELD(object_model.min_overlap,
                          "BuildObjectModel: smallest fraction of a view paired with the model"),
      GRASPD_CONFIG_FIELD(object_model.max_correspondence_m,
                          "BuildObjectModel: ICP pairing distance, m"),
      GRASPD_CONFIG_FIELD(object_model.restart_overlap,
                          "BuildObjectModel: below this overlap after the search the scene changed "
                          "and the model restarts"),
      GRASPD_CONFIG_FIELD(object_model.min_agreement,
                          "BuildObjectModel: share of near view points that must lie on the model; "
                          "less is a scene change"),
      GRASPD_CONFIG_FIELD(object_model.search_distance_m,
                          "BuildObjectModel: reach of the coarse ICP search that tells a corrupted "
                          "pose (rejected) from a scene change (restart), m; 0 = no search"),
      GRASPD_CONFIG_FIELD(generative.model_dir,
                          "depth grasp network folder (model.onnx); empty = the analytic planner"),
      GRASPD_CONFIG_FIELD(generative.card_path,
                          "its model card; empty = model_dir/model_card.yaml"),
      GRASPD_CONFIG_FIELD(generative.threads, "OpenCV DNN threads for the network"),
      GRASPD_CONFIG_FIELD(tracking.far_window,
                          "TrackGrasp: grasps averaged while the camera is far from the table"),
      GRASPD_CONFIG_FIELD(tracking.near_window,
                          "TrackGrasp: grasps averaged once within tracking.near_distance_m"),
      GRASPD_CONFIG_FIELD(tracking.near_distance_m,
                          "TrackGrasp: camera-to-table distance that switches windows, m"),
      GRASPD_CONFIG_FIELD(tracking.seen_window,
                          "TrackGrasp: frames looked back on for the LOST test"),
      GRASPD_CONFIG_FIELD(tracking.min_seen,
                          "TrackGrasp: LOST when seen in fewer of the last seen_window frames"),
      GRASPD_CONFIG_FIELD(tls.cert_file, "PEM certificate chain; set = TLS on the listening port"),
      GRASPD_CONFIG_FIELD(tls.key_file, "PEM private key of tls.cert_file"),
      GRASPD_CONFIG_FIELD(tls.client_ca_file,
                          "PEM CA bundle; set = mutual TLS (client certificates required)"),
      GRASPD_CONFIG_FIELD(auth.tokens_file,
                          "YAML file of client names, tokens and roles; set = every call but "
                          "health needs a token"),
      GRASPD_CONFIG_FIELD(insecure_robot_control,
                          "allow robot control on a non-loopback listen_address without TLS and "
                          "tokens (anyone who reaches the port can move the robots); logged on "
                          "every start"),
      GRASPD_CONFIG_FIELD(metrics.listen_address,
                          "host:port for Prometheus /metrics over HTTP; empty = none"),
      GRASPD_CONFIG_FIELD(limits.max_concurrent_streams, "open calls per HTTP/2 connection"),
      GRASPD_CONFIG_FIELD(limits.max_sessions,
                          "open streaming sessions, all clients together; more are refused with "
                          "RESOURCE_EXHAUSTED"),
      GRASPD_CONFIG_FIELD(limits.session_idle_timeout_ms,
                          "a streaming session whose client sends nothing this long is ended, ms"),
      GRASPD_CONFIG_FIELD(limits.max_in_flight_per_client,
                          "calls one client (token name, else peer address) may have open at "
                          "once; more are refused with RESOURCE_EXHAUSTED"),
      GRASPD_CONFIG_FIELD(limits.max_decoded_points,
                          "points a cloud file (or upload) may declare; checked before decoding"),
      GRASPD_CONFIG_FIELD(limits.max_decoded_pixels,
                          "width*height an image may declare; checked before decoding"),
      GRASPD_CONFIG_FIELD(limits.max_decoded_bytes_in_flight,
                          "bytes decoded scenes and images of all calls may hold at once; a "
                          "decode that does not fit is refused with RESOURCE_EXHAUSTED"),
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

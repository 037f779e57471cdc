# graspd example configuration: every key with its default. Pass it with
# `graspd --config server/graspd.example.yaml`; flags given on the command line
# override it (e.g. --queue-capacity 32). Unknown keys are an error; a bad value
# in any section stops graspd at start-up (exit 2, the key on stderr).
# Renamed keys (their old names still work until the next release, with a
# warning): keepalive.{time_ms,timeout_ms,permit_without_calls} -> keepalive_*,
# log.{format,level} -> log_format / log_level, limits.max_grasps /
# limits.max_objects -> default_max_grasps / default_max_objects,
# detector.{weights,cfg,names} -> detector.{model_path,config_path,names_path},
# segmentation.{table,threads} -> segmentation_table / segmentation_threads.
listen_address: 127.0.0.1:50051 # port 0 picks a free port; loopback by default: robot control on
                                # a network address needs tls + auth (docs/security.md)
worker_threads: 0               # planning threads; 0 = hardware concurrency
queue_capacity: 16              # waiting planning requests; more get RESOURCE_EXHAUSTED
max_message_bytes: 67108864     # 64 MiB, receive and send
keepalive_time_ms: 30000        # ping an idle connection this often
keepalive_timeout_ms: 10000     # and close it when the ping is not acknowledged in time
keepalive_permit_without_calls: true
drain_timeout_ms: 5000          # SIGTERM/SIGINT: time in-flight calls get to finish
scene_store:
  max_scenes: 64
  max_total_bytes: 1073741824   # 1 GiB over all uploaded scenes
  max_scene_bytes: 268435456    # 256 MiB per upload
  max_bytes_per_client: 536870912  # 512 MiB over one client's scenes and uploads
  ttl_s: 3600                   # a scene is dropped 1 h after its upload; 0 = kept until DeleteScene
upload_chunk_max_bytes: 1048576 # 1 MiB per UploadScene chunk
log_format: text                # text | json (one JSON object per line)
log_level: info                 # trace, debug, info, warn, error, critical, off
default_max_grasps: 16          # when a request leaves its PlanLimits.max_grasps at 0
default_max_objects: 64         # when a request leaves its PlanLimits.max_objects at 0
limits:
  max_concurrent_streams: 64    # open calls per HTTP/2 connection
  max_sessions: 32              # open streaming sessions, all clients together
  session_idle_timeout_ms: 60000
  max_in_flight_per_client: 16  # per token name, else per peer address
  max_decoded_points: 16777216  # points a cloud file or upload may declare (checked before decoding)
  max_decoded_pixels: 16777216  # width*height an image may declare (4096 x 4096)
  max_decoded_bytes_in_flight: 1073741824  # 1 GiB decoded by all calls at once; more: RESOURCE_EXHAUSTED
default_gripper:                # an OnRobot RG2; used for each gripper member a request leaves at 0
  name: parallel_jaw
  max_opening_m: 0.11
  min_opening_m: 0.0
  finger_depth_m: 0.04
  finger_width_m: 0.02
  finger_thickness_m: 0.01
  opening_margin_m: 0.01
  max_force_n: 40.0
demonstration:                  # per AnalyzeDemonstration session (pipeline E)
  max_mesh_bytes: 33554432      # 32 MiB per part mesh
  max_frame_bytes: 16777216     # 16 MiB per PNG/JPEG frame
  max_frames: 200000
  max_parts: 16
  max_fingers: 10
  max_points_per_part: 1000000
  default_points_per_part: 10000
  max_pending_frames: 10000     # frames waiting for a later glove sample
  max_pending_glove_samples: 100000  # glove samples kept for frames still to come
capture:                        # per ReconstructCapture stream (pipeline D)
  max_frames: 300
  max_image_bytes: 33554432     # 32 MiB per JPEG/PNG
  max_total_bytes: 1073741824   # 1 GiB over all images of a capture
  max_cloud_bytes: 268435456    # 256 MiB per PLY cloud capture
  max_total_bytes_all_captures: 1073741824  # 1 GiB declared by all open captures together
  default_knn_k: 10             # options left at 0 take these
  default_knn_epsilon_m: 0.005
  default_plane_distance_m: 0.005
  default_view_count: 9
  default_max_grasps_per_view: 4
robot:                          # RobotService (attached bridges)
  enabled: true                 # false = planning only: every robot call is FAILED_PRECONDITION
  heartbeat_period_ms: 200
  heartbeat_timeout_ms: 1000    # a silent bridge is detached; bridges hold when graspd is silent
  max_robots: 16
  announce_timeout_ms: 5000     # an Attach stream that does not announce its cell is ended
  emergency_stop_ack_timeout_ms: 1000  # EmergencyStop answers delivered=false without the bridge's ack
planner:                        # pipeline A (TabletopPlannerConfig)
  voxel_size_m: 0.005
  plane_distance_m: 0.01
  plane_iterations: 200
  plane_max_tilt_deg: 20.0
  cluster_tolerance_m: 0.02
  min_cluster_points: 40
  max_cluster_points: 200000
  min_object_height_m: 0.015
  max_object_height_m: 0.6
  object_clearance_m: 0.012
  box_margin_m: 0.0
  seed: 42
detector:                       # pipeline B/C object detector (OpenCV DNN); no model_path = none
  model_path: ""                # darknet .weights or .onnx, e.g. ../shared/data/detector/yolo-fastest-1.1/yolo-fastest-1.1-xl.weights
  config_path: ""               # the darknet .cfg; empty for ONNX
  names_path: ""                # class names, one per line (coco.names)
  input_width_px: 0             # 0 = from the .cfg
  input_height_px: 0
  letterbox: false
  confidence_threshold: 0.25
  nms_iou_threshold: 0.45
segmentation_table: ""          # pipeline B: class -> method YAML; empty = config/coco_segmentation_methods.yaml (built in)
segmentation_threads: 2         # objects of one request segmented in parallel
segmentation:                   # pipeline B class-aware segmentation
  voxel_size_m: 0.004
  plane_distance_m: 0.01
  cylinder_distance_m: 0.01
antipodal:                      # antipodal grasp sampler
  num_samples: 200
  num_orientations: 8
  friction_coefficient: 0.5
  min_points_in_closing_region: 10
object_model:                   # BuildObjectModel defaults
  voxel_size_m: 0.005
  max_rotation_deg: 10.0
  max_translation_m: 0.05
  max_fitness_m: 0.01
  min_overlap: 0.3
  max_correspondence_m: 0.02
  restart_overlap: 0.1
  min_agreement: 0.75
  search_distance_m: 0.2
generative:                     # pipeline C depth planner; no model_dir = the analytic planner
  model_dir: ""                 # e.g. ../shared/data/models/grconvnet3_cornell_rgbd_ch16
  card_path: ""                 # e.g. models/grconvnet3_cornell_rgbd_ch16/model_card.yaml
  threads: 1
tracking:                       # TrackGrasp defaults
  far_window: 10
  near_window: 20
  near_distance_m: 0.2
  seen_window: 10
  min_seen: 5
tls:                            # no cert_file = plaintext
  cert_file: ""
  key_file: ""
  client_ca_file: ""            # set = mutual TLS
auth:
  tokens_file: ""               # set = every call but health needs a token (see docs/security.md)
insecure_robot_control: false   # true = robot control on a network address without tls + auth
                                # (anyone who reaches the port moves the robots); logged each start
metrics:
  listen_address: ""            # e.g. 0.0.0.0:9464 serves Prometheus /metrics

# graspd-bridge cell file: two UR5 arms with OnRobot RG6 grippers on one table.
# Against the simulators (graspd-ur-sim, graspd-gripper-sim) on this machine.
robot_name: cell-1
frame_id: cell
graspd_address: 127.0.0.1:50051
# TLS towards graspd (docs/security.md); leave out for plaintext. Any key set = TLS.
# graspd_tls:
#   ca_file: /etc/graspd/ca.pem          # roots for graspd's certificate ("" = system roots)
#   cert_file: /etc/graspd/bridge.pem    # client certificate, for graspd with tls.client_ca_file
#   key_file: /etc/graspd/bridge.key     # its key (required with cert_file)
#   server_name: graspd.example.internal # name checked against graspd's certificate
# A file holding this bridge's token (a role-bridge entry of graspd's auth.tokens_file).
# graspd_token_file: /etc/graspd/bridge.token
table_height_m: 0.0
table_clearance_m: 0.01            # the tool centre, gripper body and fingers stay this far above the table
heartbeat_period_ms: 200           # at most max_heartbeat_timeout_ms / 2
max_heartbeat_timeout_ms: 2000     # graspd's heartbeat timeout is clamped to this (≤ 60000)
max_watchdog_ms: 500               # the largest external_control.watchdog_ms allowed (≤ 5000)
default_speed_scale: 0.5
lift_m: 0.10
pregrasp_m: 0.08
arms:
  - name: left
    model: ur5
    # false: the bridge never powers this arm on or releases its brakes; a person does it at the
    # pendant, and a job on an arm that is not RUNNING fails with that reason.
    auto_enable: false
    base: {position: [0.0, -0.45, 0.0], rpy_deg: [0, 0, 0]}
    # host: the controller; the only peer the external-control ports below accept.
    controller: {host: 127.0.0.1, rtde_port: 30004, dashboard_port: 29999, script_port: 30002}
    external_control:
      listen_host: 127.0.0.1
      robot_reachable_host: 127.0.0.1
      reverse_port: 50001
      trajectory_port: 50003
      script_command_port: 50004
      watchdog_ms: 100               # in (20, max_watchdog_ms]: above the bridge's 20 ms keepalive
    # body_size_m: the body's x (closing) and y from the flange to the finger roots; finger_size_m: each
    # finger's thickness, width and length (tip at the tool centre), at the widest opening.
    gripper: {type: onrobot_rg6, host: 127.0.0.1, port: 502, tcp_offset_m: 0.20,
              body_size_m: [0.09, 0.07], finger_size_m: [0.02, 0.03, 0.06]}
    workspace: {min: [-0.8, -1.0, -0.02], max: [0.8, 1.0, 1.0]}
    # The cell's joint limits (rad), within the UR5's own ([-2π, 2π], the elbow [-π, π]).
    joint_limits:
      min_rad: [-6.2832, -6.2832, -3.1416, -6.2832, -6.2832, -6.2832]
      max_rad: [6.2832, 6.2832, 3.1416, 6.2832, 6.2832, 6.2832]
    caps: {max_joint_speed_rad_s: 1.5, max_joint_accel_rad_s2: 10.0, max_tool_speed_m_s: 0.5}

# graspd-bridge cell file for compose.yaml: one UR5 on the simulated controller
# (service ur-sim) with an OnRobot RG6 on the gripper simulator (service
# gripper-sim). Host names are compose service names on the compose network.
robot_name: cell-1
frame_id: cell
graspd_address: graspd:50051
table_height_m: 0.0
table_clearance_m: 0.01
heartbeat_period_ms: 200
default_speed_scale: 0.5
lift_m: 0.10
pregrasp_m: 0.08
arms:
  - name: arm
    model: ur5
    # The simulated controller starts powered off; this demo cell lets the bridge power it on
    # and release the brakes (a real cell leaves that to the pendant: auto_enable: false).
    auto_enable: true
    base: {position: [0.0, -0.45, 0.0], rpy_deg: [0, 0, 0]}
    controller: {host: ur-sim, rtde_port: 30004, dashboard_port: 29999, script_port: 30002}
    external_control:
      listen_host: 0.0.0.0          # the simulated controller connects back to the bridge
      robot_reachable_host: bridge  # the bridge's service name, as the controller resolves it
      reverse_port: 50001
      trajectory_port: 50003
      script_command_port: 50004
      watchdog_ms: 200
    # 5020, not Modbus's 502: the image runs as uid 10001, which cannot bind ports below 1024.
    gripper: {type: onrobot_rg6, host: gripper-sim, port: 5020, tcp_offset_m: 0.20}
    workspace: {min: [-0.8, -1.0, -0.02], max: [0.8, 1.0, 1.0]}
    caps: {max_joint_speed_rad_s: 1.5, max_joint_accel_rad_s2: 10.0, max_tool_speed_m_s: 0.5}

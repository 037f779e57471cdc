# The robot-control graspd's configuration (deployment.yaml beside this file):
# the planning replicas' settings (../configmap.yaml) with RobotService on.
# A robot's state (its bridge's Attach stream, its job, its emergency stops)
# lives in this one process, so bridges, Pick, ListRobots and EmergencyStop
# must all reach the same pod: docs/operations.md "Robot control topology".
apiVersion: v1
kind: ConfigMap
metadata:
  name: graspd-robot-config
  namespace: graspd
  labels:
    app.kubernetes.io/name: graspd
    app.kubernetes.io/component: robot-control
data:
  graspd.yaml: |
    listen_address: 0.0.0.0:50051   # gRPC; the Deployment's containerPort "grpc"
    robot:
      enabled: true
      heartbeat_period_ms: 200
      heartbeat_timeout_ms: 1000
      max_robots: 16
      announce_timeout_ms: 5000     # an Attach stream must announce its cell within this
      emergency_stop_ack_timeout_ms: 1000  # EmergencyStop: delivered only with the bridge's ack
    # Robot control on the pod network needs TLS and tokens (docs/security.md).
    tls:
      cert_file: /etc/graspd/tls/tls.crt
      key_file: /etc/graspd/tls/tls.key
    auth:
      tokens_file: /etc/graspd/auth/tokens.yaml
    worker_threads: 2               # Pick plans here too; = the CPU limit of the container
    queue_capacity: 16
    drain_timeout_ms: 20000         # SIGTERM drains this long; < terminationGracePeriodSeconds
    log_format: json
    log_level: info
    metrics:
      listen_address: 0.0.0.0:9464

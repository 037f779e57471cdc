# graspd's configuration (keys and defaults: server/graspd.example.yaml),
# mounted at /etc/graspd/graspd.yaml by deployment.yaml. Edit, apply, then
# `kubectl -n graspd rollout restart deployment/graspd`.
apiVersion: v1
kind: ConfigMap
metadata:
  name: graspd-config
  namespace: graspd
  labels:
    app.kubernetes.io/name: graspd
data:
  graspd.yaml: |
    listen_address: 0.0.0.0:50051   # gRPC; the Deployment's containerPort "grpc"
    worker_threads: 2               # = the CPU limit of the container
    queue_capacity: 16
    drain_timeout_ms: 20000         # SIGTERM drains this long; < terminationGracePeriodSeconds
    log_format: json                # one JSON object per line, for the cluster's log collector
    log_level: info
    metrics:
      listen_address: 0.0.0.0:9464  # Prometheus /metrics; containerPort "metrics"
    limits:
      max_in_flight_per_client: 16

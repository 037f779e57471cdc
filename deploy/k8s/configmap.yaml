# graspd's configuration (keys and defaults: server/graspd.example.yaml),
# mounted at /etc/graspd/config/graspd.yaml by deployment.yaml. Edit, apply, then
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
    # Planning only: replicas behind an HPA cannot host robot cells (a bridge
    # attaches to one pod, a Pick lands on any). Run a cell's graspd next to it.
    robot:
      enabled: false
    # TLS and per-client tokens from the Secrets mounted by deployment.yaml
    # (docs/security.md "Kubernetes"): the pod network is shared, so graspd
    # never accepts tokens in plaintext on 0.0.0.0.
    tls:
      cert_file: /etc/graspd/tls/tls.crt
      key_file: /etc/graspd/tls/tls.key
    auth:
      tokens_file: /etc/graspd/auth/tokens.yaml
    worker_threads: 2               # = the CPU limit of the container
    queue_capacity: 16
    drain_timeout_ms: 20000         # SIGTERM drains this long; < terminationGracePeriodSeconds
    log_format: json                # one JSON object per line, for the cluster's log collector
    log_level: info
    metrics:
      listen_address: 0.0.0.0:9464  # Prometheus /metrics; containerPort "metrics"
    limits:
      max_in_flight_per_client: 16

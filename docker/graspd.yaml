# graspd in a container (docker/Dockerfile CMD; installed as
# /opt/graspd/share/graspd/graspd.yaml). Keys and defaults:
# server/graspd.example.yaml. Mount another file and pass --config to change it;
# command-line flags override it.
listen_address: 0.0.0.0:50051   # gRPC, every interface of the container (set explicitly:
                                # graspd's default is 127.0.0.1, unreachable from outside)
robot:
  enabled: false                # planning only: the image's default answers every RobotService
                                # call FAILED_PRECONDITION. A robot cell: TLS + tokens
                                # (docs/security.md), or compose.yaml's simulated cell.
worker_threads: 0               # = the CPUs the container sees
drain_timeout_ms: 5000          # SIGTERM (podman stop / Kubernetes) drains this long
log_format: json                # one JSON object per line on stderr, for log collectors
log_level: info
metrics:
  listen_address: 0.0.0.0:9464  # Prometheus /metrics

# graspd in a container (docker/Dockerfile CMD; installed as
# /opt/graspd/share/graspd/graspd.yaml). Keys and defaults:
# server/graspd.example.yaml. Mount another file and pass --config to change it;
# command-line flags override it.
listen_address: 0.0.0.0:50051   # gRPC, every interface of the container
worker_threads: 0               # = the CPUs the container sees
drain_timeout_ms: 5000          # SIGTERM (podman stop / Kubernetes) drains this long
log_format: json                # one JSON object per line on stderr, for log collectors
log_level: info
metrics:
  listen_address: 0.0.0.0:9464  # Prometheus /metrics

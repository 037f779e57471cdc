# A simulated robot cell from one image (docker/Dockerfile, target runtime or
# runtime-prebuilt): graspd, a simulated UR5 controller, a simulated OnRobot RG6
# and graspd-bridge attaching the cell to graspd (cell file docker/compose-cell.yaml).
#   podman build --format docker -f docker/Dockerfile --target runtime -t localhost/graspd:latest .
#   podman-compose up -d        (or: docker compose up -d)
#   graspctl --server 127.0.0.1:50051 robots                       # cell-1 attached
#   graspctl --server 127.0.0.1:50051 pick --robot cell-1 --example --place 0,0.25,0.08,1,0,0,0
# Every service has a real health check: grpc.health.v1 for graspd, a TCP connect
# to the simulators' protocol ports (graspd-health-probe --tcp), and for the bridge
# "cell-1 is attached" as graspd lists it. The bridge starts only once all are healthy.
x-graspd-image: &graspd-image
  image: ${GRASPD_IMAGE:-localhost/graspd:latest}
  restart: unless-stopped
  stop_signal: SIGTERM

services:
  graspd:
    <<: *graspd-image
    # The image's config is planning only; this simulated cell turns robot control
    # on without TLS or tokens, which graspd allows on 0.0.0.0 only with
    # --insecure-robot-control (logged on every start). The ports are published
    # on the host's loopback only. A real cell: TLS + tokens (docs/security.md).
    command: ["graspd", "--config", "/opt/graspd/share/graspd/graspd.yaml",
              "--robot-enabled", "true", "--insecure-robot-control", "true"]
    ports: ["127.0.0.1:50051:50051", "127.0.0.1:9464:9464"]
    healthcheck:
      test: ["CMD", "graspd-health-probe", "--address", "127.0.0.1:50051", "--timeout-ms", "3000"]
      interval: 5s
      timeout: 5s
      retries: 5
      start_period: 10s

  ur-sim:
    <<: *graspd-image
    command: ["graspd-ur-sim", "--host", "0.0.0.0", "--rtde-port", "30004", "--primary-port", "30001",
              "--secondary-port", "30002", "--dashboard-port", "29999"]
    healthcheck:
      test: ["CMD", "graspd-health-probe", "--tcp", "127.0.0.1:29999", "--timeout-ms", "2000"]
      interval: 5s
      timeout: 5s
      retries: 5

  gripper-sim:
    <<: *graspd-image
    command: ["graspd-gripper-sim", "--type", "onrobot_rg6", "--host", "0.0.0.0", "--port", "5020",
              "--object-width-m", "0.05"]
    healthcheck:
      test: ["CMD", "graspd-health-probe", "--tcp", "127.0.0.1:5020", "--timeout-ms", "2000"]
      interval: 5s
      timeout: 5s
      retries: 5

  bridge:
    <<: *graspd-image
    hostname: bridge
    # docker/compose-cell.yaml, installed in the image; mount your own cell file over it.
    command: ["graspd-bridge", "--cell", "/opt/graspd/share/graspd/compose-cell.yaml",
              "--graspd", "graspd:50051"]
    depends_on:
      graspd: {condition: service_healthy}
      ur-sim: {condition: service_healthy}
      gripper-sim: {condition: service_healthy}
    healthcheck:
      test: ["CMD-SHELL", "graspctl --server graspd:50051 robots | grep -q '^cell-1'"]
      interval: 5s
      timeout: 5s
      retries: 5
      start_period: 5s

# server/limits: admission for a shared service — per-client in-flight calls,
# open streaming sessions, idle-session watchdog (ServiceLimits, keys limits.*),
# and the server-wide byte budgets (decoding in flight, open captures).
graspd_library(graspd_server_limits
  SOURCES call_admission.cc byte_budget.cc decode_admission.cc
  PUBLIC_DEPS graspd_core_common graspd_core_io graspd_server_config gRPC::grpc++
              Threads::Threads
  PRIVATE_DEPS graspd_server_security)

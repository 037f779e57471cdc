# Bounded planning worker pool (admission control).
graspd_library(graspd_server_pool
  SOURCES planning_worker_pool.cc
  PUBLIC_DEPS graspd_core_common Threads::Threads)

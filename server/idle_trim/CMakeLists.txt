# Gives freed heap back to the kernel once the pool has been idle (graspd main).
graspd_library(graspd_server_idle_trim
  SOURCES idle_memory_trimmer.cc
  PUBLIC_DEPS Threads::Threads)

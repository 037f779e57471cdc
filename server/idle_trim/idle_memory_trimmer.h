#pragma once
// Hands freed heap memory back to the kernel once the server has gone quiet.
// main.cc keeps freed blocks in the heap while planning (mallopt: no trim, no
// mmap for frame-sized buffers) because re-faulting them costs more than the
// plan; after a burst of load that leaves the peak working set resident. This
// polls a probe every `poll`; when the probe has been idle (nothing queued or
// running, no task finished) for `idle_delay` after some activity, it calls
// `trim` once (ReleaseFreeHeap in graspd). Under load it never trims. A
// background thread; the destructor stops it. Thread-safe.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

namespace graspd::server {

struct PoolActivity {
  bool idle = true;             // nothing queued or running
  std::uint64_t completed = 0;  // tasks finished so far (monotonic)
};

class IdleMemoryTrimmer {
 public:
  using Probe = std::function<PoolActivity()>;
  // The first trim comes after the first idle_delay (start-up allocations count
  // as activity).
  IdleMemoryTrimmer(Probe probe, std::function<void()> trim, std::chrono::milliseconds idle_delay,
                    std::chrono::milliseconds poll);
  ~IdleMemoryTrimmer();
  IdleMemoryTrimmer(const IdleMemoryTrimmer&) = delete;
  IdleMemoryTrimmer& operator=(const IdleMemoryTrimmer&) = delete;

  std::uint64_t trims() const;  // how many times `trim` ran

 private:
  void Loop();

  const Probe probe_;
  const std::function<void()> trim_;
  const std::chrono::milliseconds idle_delay_, poll_;
  mutable std::mutex mu_;
  std::condition_variable stop_cv_;
  bool stopping_ = false;
  std::uint64_t trims_ = 0;
  std::thread thread_;
};

// malloc_trim(0): returns free heap pages of every arena to the kernel.
void ReleaseFreeHeap();

}  // namespace graspd::server

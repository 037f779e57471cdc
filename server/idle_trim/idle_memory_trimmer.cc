#include "server/idle_trim/idle_memory_trimmer.h"

#include <malloc.h>

namespace graspd::server {

IdleMemoryTrimmer::IdleMemoryTrimmer(Probe probe, std::function<void()> trim,
                                     std::chrono::milliseconds idle_delay,
                                     std::chrono::milliseconds poll)
    : probe_(std::move(probe)),
      trim_(std::move(trim)),
      idle_delay_(idle_delay),
      poll_(poll),
      thread_([this] { Loop(); }) {}

IdleMemoryTrimmer::~IdleMemoryTrimmer() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
  }
  stop_cv_.notify_all();
  thread_.join();
}

std::uint64_t IdleMemoryTrimmer::trims() const {
  std::lock_guard<std::mutex> lock(mu_);
  return trims_;
}

void IdleMemoryTrimmer::Loop() {
  using Clock = std::chrono::steady_clock;
  bool dirty = true;  // something may have been freed since the last trim
  std::uint64_t last_completed = probe_().completed;
  Clock::time_point quiet_since = Clock::now();
  std::unique_lock<std::mutex> lock(mu_);
  while (!stop_cv_.wait_for(lock, poll_, [this] { return stopping_; })) {
    lock.unlock();
    const PoolActivity now = probe_();
    if (!now.idle || now.completed != last_completed) {
      last_completed = now.completed;
      quiet_since = Clock::now();
      dirty = true;
    } else if (dirty && Clock::now() - quiet_since >= idle_delay_) {
      trim_();
      dirty = false;
      lock.lock();
      ++trims_;
      continue;
    }
    lock.lock();
  }
}

void ReleaseFreeHeap() { malloc_trim(0); }

}  // namespace graspd::server

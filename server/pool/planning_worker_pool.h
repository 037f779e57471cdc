#pragma once
// A fixed set of worker threads fed by a bounded FIFO queue: admission control
// for CPU-heavy work. TrySubmit never blocks; it refuses work when the queue
// already holds `queue_capacity` tasks (running tasks do not count) or the pool
// is shutting down. Thread-safe.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace graspd::server {

class PlanningWorkerPool {
 public:
  PlanningWorkerPool(int threads, std::size_t queue_capacity);
  // Shutdown().
  ~PlanningWorkerPool();
  PlanningWorkerPool(const PlanningWorkerPool&) = delete;
  PlanningWorkerPool& operator=(const PlanningWorkerPool&) = delete;

  // False (and `task` is dropped unrun) when the queue is full or the pool shut down.
  bool TrySubmit(std::function<void()> task);

  // Stops accepting, runs every task already queued, joins the threads. Idempotent.
  void Shutdown();

  // True once no task is queued or running; false when `timeout` passed first.
  bool WaitIdle(std::chrono::milliseconds timeout) const;

  std::size_t queued() const;
  std::size_t running() const;
  std::uint64_t completed() const;  // tasks run to their end so far
  std::size_t queue_capacity() const { return queue_capacity_; }
  int threads() const { return static_cast<int>(threads_.size()); }

 private:
  void WorkerLoop();

  const std::size_t queue_capacity_;
  mutable std::mutex mu_;
  std::condition_variable work_ready_;
  mutable std::condition_variable idle_;
  std::deque<std::function<void()>> queue_;
  std::size_t running_ = 0;
  std::uint64_t completed_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace graspd::server

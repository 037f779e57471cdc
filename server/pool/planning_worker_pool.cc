#include "server/pool/planning_worker_pool.h"

#include "core/common/check.h"

namespace graspd::server {

PlanningWorkerPool::PlanningWorkerPool(int threads, std::size_t queue_capacity)
    : queue_capacity_(queue_capacity) {
  GRASPD_CHECK(threads > 0);
  threads_.reserve(static_cast<std::size_t>(threads));
  for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { WorkerLoop(); });
}

PlanningWorkerPool::~PlanningWorkerPool() { Shutdown(); }

bool PlanningWorkerPool::TrySubmit(std::function<void()> task) {
  {
    std::lock_guard lock(mu_);
    if (stopping_ || queue_.size() >= queue_capacity_) return false;
    queue_.push_back(std::move(task));
  }
  work_ready_.notify_one();
  return true;
}

void PlanningWorkerPool::Shutdown() {
  {
    std::lock_guard lock(mu_);
    stopping_ = true;
  }
  work_ready_.notify_all();
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
}

bool PlanningWorkerPool::WaitIdle(std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mu_);
  return idle_.wait_for(lock, timeout, [this] { return queue_.empty() && running_ == 0; });
}

std::size_t PlanningWorkerPool::queued() const {
  std::lock_guard lock(mu_);
  return queue_.size();
}

std::size_t PlanningWorkerPool::running() const {
  std::lock_guard lock(mu_);
  return running_;
}

std::uint64_t PlanningWorkerPool::completed() const {
  std::lock_guard lock(mu_);
  return completed_;
}

void PlanningWorkerPool::WorkerLoop() {
  std::unique_lock lock(mu_);
  while (true) {
    work_ready_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    // Queued work still runs during shutdown: every task owns a call that must be answered.
    if (queue_.empty()) return;
    std::function<void()> task = std::move(queue_.front());
    queue_.pop_front();
    ++running_;
    lock.unlock();
    task();
    task = nullptr;  // destroy captures outside the lock as well
    lock.lock();
    --running_;
    ++completed_;
    if (queue_.empty() && running_ == 0) idle_.notify_all();
  }
}

}  // namespace graspd::server

// PlanningWorkerPool: bounded admission, FIFO, shutdown runs what was queued.
#include <atomic>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "server/pool/planning_worker_pool.h"

namespace graspd::server {
namespace {

using namespace std::chrono_literals;

TEST(PlanningWorkerPoolTest, RunsEverySubmittedTask) {
  PlanningWorkerPool pool(3, 1000);
  std::atomic<int> ran{0};
  for (int i = 0; i < 500; ++i) ASSERT_TRUE(pool.TrySubmit([&] { ++ran; }));
  EXPECT_TRUE(pool.WaitIdle(5s));
  EXPECT_EQ(ran.load(), 500);
  EXPECT_EQ(pool.threads(), 3);
}

TEST(PlanningWorkerPoolTest, RefusesWhenTheQueueIsFull) {
  PlanningWorkerPool pool(1, 2);
  std::promise<void> started, release;
  std::shared_future<void> released = release.get_future().share();
  ASSERT_TRUE(pool.TrySubmit([&] {
    started.set_value();
    released.wait();
  }));
  started.get_future().wait();  // the worker is busy; the queue is empty
  EXPECT_EQ(pool.running(), 1u);
  EXPECT_TRUE(pool.TrySubmit([] {}));
  EXPECT_TRUE(pool.TrySubmit([] {}));
  EXPECT_EQ(pool.queued(), 2u);
  EXPECT_FALSE(pool.TrySubmit([] {}));  // capacity 2 counts waiting tasks only
  EXPECT_FALSE(pool.WaitIdle(20ms));
  release.set_value();
  EXPECT_TRUE(pool.WaitIdle(5s));
  EXPECT_TRUE(pool.TrySubmit([] {}));  // room again
}

TEST(PlanningWorkerPoolTest, OneWorkerRunsInSubmissionOrder) {
  PlanningWorkerPool pool(1, 100);
  std::vector<int> order;
  std::mutex mu;
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(pool.TrySubmit([&, i] {
      std::lock_guard lock(mu);
      order.push_back(i);
    }));
  }
  ASSERT_TRUE(pool.WaitIdle(5s));
  for (int i = 0; i < 50; ++i) EXPECT_EQ(order[static_cast<std::size_t>(i)], i);
}

TEST(PlanningWorkerPoolTest, ShutdownRunsQueuedTasksThenRefuses) {
  std::atomic<int> ran{0};
  PlanningWorkerPool pool(1, 10);
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(pool.TrySubmit([&] {
      std::this_thread::sleep_for(1ms);
      ++ran;
    }));
  }
  pool.Shutdown();
  EXPECT_EQ(ran.load(), 10);  // every queued call still gets its answer
  EXPECT_FALSE(pool.TrySubmit([] {}));
  pool.Shutdown();  // idempotent
}

TEST(PlanningWorkerPoolTest, ConcurrentSubmittersNeverExceedCapacity) {
  PlanningWorkerPool pool(2, 8);
  std::atomic<int> accepted{0}, ran{0}, max_queued{0};
  std::vector<std::thread> submitters;
  for (int t = 0; t < 4; ++t) {
    submitters.emplace_back([&] {
      for (int i = 0; i < 200; ++i) {
        if (pool.TrySubmit([&] {
              ++ran;
              std::this_thread::sleep_for(50us);
            })) {
          ++accepted;
        }
        int q = static_cast<int>(pool.queued());
        int seen = max_queued.load();
        while (q > seen && !max_queued.compare_exchange_weak(seen, q)) {
        }
      }
    });
  }
  for (std::thread& t : submitters) t.join();
  ASSERT_TRUE(pool.WaitIdle(10s));
  EXPECT_EQ(ran.load(), accepted.load());
  EXPECT_LE(max_queued.load(), 8);
  EXPECT_GT(accepted.load(), 0);
}

}  // namespace
}  // namespace graspd::server

// IdleMemoryTrimmer against a scripted probe: it trims once after activity
// has stopped, never while the pool is busy, and not again until new work
// finished. Waits are generous; nothing asserts how fast it reacts.
#include "server/idle_trim/idle_memory_trimmer.h"

#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "tests/support/wait_for.h"

namespace graspd::server {
namespace {

using graspd::testing::WaitFor;
using std::chrono::milliseconds;

// How long a test waits for the trimmer's thread to trim.
constexpr std::chrono::seconds kTrimmed{30};

struct ScriptedPool {
  std::atomic<bool> idle{true};
  std::atomic<std::uint64_t> completed{0};
  IdleMemoryTrimmer::Probe probe() {
    return [this] { return PoolActivity{idle.load(), completed.load()}; };
  }
};

TEST(IdleMemoryTrimmerTest, TrimsOnceWhenQuietThenOnlyAfterNewWork) {
  ScriptedPool pool;
  std::atomic<int> trims{0};
  IdleMemoryTrimmer trimmer(
      pool.probe(), [&] { ++trims; }, milliseconds(50), milliseconds(5));
  ASSERT_TRUE(WaitFor([&] { return trims.load() == 1; }, kTrimmed));  // start-up counts as activity
  std::this_thread::sleep_for(milliseconds(300));
  EXPECT_EQ(trims.load(), 1);  // nothing happened since: nothing to give back
  pool.completed = 3;          // a burst that finished between two polls
  ASSERT_TRUE(WaitFor([&] { return trims.load() == 2; }, kTrimmed));
  EXPECT_TRUE(WaitFor([&] { return trimmer.trims() == 2u; }, kTrimmed));
}

TEST(IdleMemoryTrimmerTest, NeverTrimsWhileBusy) {
  ScriptedPool pool;
  std::atomic<int> trims{0};
  IdleMemoryTrimmer trimmer(
      pool.probe(), [&] { ++trims; }, milliseconds(50), milliseconds(5));
  ASSERT_TRUE(WaitFor([&] { return trims.load() == 1; }, kTrimmed));
  pool.idle = false;  // load starts: work is always queued or running
  const int before = trims.load();
  for (int i = 0; i < 60; ++i) {
    pool.completed += 1;
    std::this_thread::sleep_for(milliseconds(10));
  }
  EXPECT_LE(trims.load(), before + 1);  // at most the poll that raced the switch to busy
  const int busy = trims.load();
  std::this_thread::sleep_for(milliseconds(300));
  EXPECT_EQ(trims.load(), busy);  // still busy: no trim
  pool.idle = true;               // load over
  EXPECT_TRUE(WaitFor([&] { return trims.load() == busy + 1; }, kTrimmed));
}

}  // namespace
}  // namespace graspd::server

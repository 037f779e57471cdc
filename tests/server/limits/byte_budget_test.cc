// ByteBudget: a shared byte limit taken by reservations that give their bytes
// back when destroyed; a request that does not fit is refused at once
// (RESOURCE_EXHAUSTED naming the key), never queued.
#include "server/limits/byte_budget.h"

#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace graspd::server {
namespace {

TEST(ByteBudgetTest, ReservationsShareTheLimitAndGiveBackOnDestruction) {
  ByteBudget budget(1000, "limits.max_decoded_bytes_in_flight");
  Result<ByteReservation> a = budget.Reserve(600);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(budget.used_bytes(), 600);
  Result<ByteReservation> b = budget.Reserve(600);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().code, ErrorCode::kResourceExhausted);
  EXPECT_EQ(b.error().field, "limits.max_decoded_bytes_in_flight");
  EXPECT_NE(b.error().message.find("600 bytes"), std::string::npos) << b.error().message;
  {
    Result<ByteReservation> c = budget.Reserve(400);  // exactly what is left
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(budget.used_bytes(), 1000);
  }
  EXPECT_EQ(budget.used_bytes(), 600);
  ByteReservation moved = std::move(a).value();
  EXPECT_EQ(budget.used_bytes(), 600);  // a move does not release
  moved.reset();
  moved.reset();  // idempotent
  EXPECT_EQ(budget.used_bytes(), 0);
  EXPECT_TRUE(budget.Reserve(1000).ok());
}

TEST(ByteBudgetTest, OneRequestLargerThanTheWholeBudgetIsRefusedEvenWhenIdle) {
  ByteBudget budget(1000, "key");
  Result<ByteReservation> r = budget.Reserve(1001);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kResourceExhausted);
  // Retrying cannot help: the message says so instead of "retry later".
  EXPECT_NE(r.error().message.find("exceed the whole budget of 1000"), std::string::npos)
      << r.error().message;
  EXPECT_EQ(budget.used_bytes(), 0);
}

TEST(ByteBudgetTest, GrowTakesMoreOrLeavesTheReservationAsItWas) {
  ByteBudget budget(1000, "capture.max_total_bytes_all_captures");
  ByteReservation r = budget.Reserve(100).value();
  EXPECT_FALSE(r.Grow(800).has_value());
  EXPECT_EQ(r.bytes(), 900);
  MaybeError e = r.Grow(101);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field, "capture.max_total_bytes_all_captures");
  EXPECT_EQ(r.bytes(), 900);
  EXPECT_EQ(budget.used_bytes(), 900);
  r.reset();
  EXPECT_EQ(budget.used_bytes(), 0);
}

TEST(ByteBudgetTest, ConcurrentReservationsNeverExceedTheLimit) {
  ByteBudget budget(10'000, "key");
  std::vector<std::thread> threads;
  std::atomic<bool> over{false};
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 2000; ++i) {
        Result<ByteReservation> r = budget.Reserve(3000);
        if (budget.used_bytes() > 10'000) over = true;
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_FALSE(over.load());
  EXPECT_EQ(budget.used_bytes(), 0);
}

}  // namespace
}  // namespace graspd::server

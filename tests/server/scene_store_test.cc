// SceneStore: reservations, limits without eviction (errors naming the
// scene_store.* key), visibility only on commit, scenes owned by the uploading
// client (another client sees NOT_FOUND), expiry after scene_store.ttl_s and
// Delete.
#include <chrono>

#include <gtest/gtest.h>

#include "server/scenes/scene_store.h"

namespace graspd::server {
namespace {

std::shared_ptr<const PointCloud> Cloud(std::size_t n) {
  return std::make_shared<const PointCloud>(
      PointCloud::Unorganized(std::vector<Eigen::Vector3f>(n, Eigen::Vector3f::Zero()), "f"));
}

constexpr char kA[] = "client-a";
constexpr char kB[] = "client-b";

SceneStoreLimits Limits(std::int64_t scenes, std::int64_t bytes) {
  SceneStoreLimits l;
  l.max_scenes = scenes;
  l.max_total_bytes = bytes;
  return l;
}

TEST(SceneStoreTest, CommittedSceneIsFoundAndShared) {
  SceneStore store(Limits(4, 1 << 20));
  Result<SceneStore::Reservation> r = store.Reserve(kA, "a", 100);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(store.Find(kA, "a").ok());  // not visible while uploading
  auto cloud = Cloud(10);
  ASSERT_FALSE(r->Commit(cloud).has_value());
  Result<std::shared_ptr<const PointCloud>> found = store.Find(kA, "a");
  ASSERT_TRUE(found.ok());
  EXPECT_EQ(found->get(), cloud.get());  // no copy, no re-parse
  EXPECT_EQ(store.used_bytes(), SceneStore::FootprintBytes(*cloud));
}

TEST(SceneStoreTest, DroppedReservationLeavesNothing) {
  SceneStore store(Limits(1, 1000));
  { ASSERT_TRUE(store.Reserve(kA, "a", 500).ok()); }
  EXPECT_EQ(store.used_bytes(), 0);
  EXPECT_EQ(store.scene_count(), 0u);
  Result<std::shared_ptr<const PointCloud>> missing = store.Find(kA, "a");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kNotFound);
  EXPECT_EQ(missing.error().field, "scene_name");
  EXPECT_TRUE(store.Reserve(kA, "b", 500).ok());  // the slot is free again
}

TEST(SceneStoreTest, FullStoreRefusesAndKeepsOldScenes) {
  SceneStore store(Limits(1, 1 << 20));
  ASSERT_FALSE(store.Reserve(kA, "old", 10).value().Commit(Cloud(1)).has_value());
  Result<SceneStore::Reservation> r = store.Reserve(kA, "new", 10);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kResourceExhausted);
  EXPECT_EQ(r.error().field, "scene_store.max_scenes");
  EXPECT_TRUE(store.Find(kA, "old").ok());
  EXPECT_TRUE(store.Reserve(kA, "old", 10).ok());  // replacing needs no new slot
}

TEST(SceneStoreTest, ByteLimitCountsReservationsAndParsedClouds) {
  SceneStore store(Limits(10, 1000));
  Result<SceneStore::Reservation> a = store.Reserve(kA, "a", 600);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(store.Reserve(kA, "b", 600).error().code, ErrorCode::kResourceExhausted);
  EXPECT_EQ(store.Reserve(kA, "b", 600).error().field, "scene_store.max_total_bytes");
  // A parsed cloud larger than the limit is refused at commit and not stored.
  MaybeError e = a->Commit(Cloud(1000));  // 12000 bytes
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->code, ErrorCode::kResourceExhausted);
  EXPECT_FALSE(store.Find(kA, "a").ok());
  EXPECT_EQ(store.used_bytes(), 0);
}

TEST(SceneStoreTest, ConcurrentUploadOfOneNameIsRefused) {
  SceneStore store(Limits(10, 1000));
  Result<SceneStore::Reservation> a = store.Reserve(kA, "a", 10);
  ASSERT_TRUE(a.ok());
  Result<SceneStore::Reservation> again = store.Reserve(kA, "a", 10);
  ASSERT_FALSE(again.ok());
  EXPECT_EQ(again.error().code, ErrorCode::kFailedPrecondition);
}

TEST(SceneStoreTest, CommitReplacesAndFreesTheOldScene) {
  SceneStore store(Limits(10, 1 << 20));
  ASSERT_FALSE(store.Reserve(kA, "a", 10).value().Commit(Cloud(100)).has_value());
  ASSERT_FALSE(store.Reserve(kA, "a", 10).value().Commit(Cloud(5)).has_value());
  EXPECT_EQ(store.scene_count(), 1u);
  EXPECT_EQ(store.Find(kA, "a").value()->size(), 5u);
  EXPECT_EQ(store.used_bytes(), SceneStore::FootprintBytes(*Cloud(5)));
}

TEST(SceneStoreTest, AnotherClientsSceneIsNotFoundAndNotReplaced) {
  SceneStore store(Limits(10, 1 << 20));
  auto mine = Cloud(3);
  ASSERT_FALSE(store.Reserve(kA, "cell", 10).value().Commit(mine).has_value());
  Result<std::shared_ptr<const PointCloud>> theirs = store.Find(kB, "cell");
  ASSERT_FALSE(theirs.ok());
  EXPECT_EQ(theirs.error().code, ErrorCode::kNotFound);
  // The same words as for a name nobody uploaded: existence is not revealed.
  EXPECT_EQ(theirs.error().message, store.Find(kB, "cell").error().message);
  EXPECT_EQ(theirs.error().ToString(), "scene_name: no uploaded scene named 'cell'");
  // B's upload under the same name is B's own scene; A's is untouched.
  ASSERT_FALSE(store.Reserve(kB, "cell", 10).value().Commit(Cloud(5)).has_value());
  EXPECT_EQ(store.Find(kA, "cell").value().get(), mine.get());
  EXPECT_EQ(store.Find(kB, "cell").value()->size(), 5u);
  EXPECT_EQ(store.scene_count(), 2u);
  // A concurrent upload of one name by two clients is no conflict either.
  Result<SceneStore::Reservation> a = store.Reserve(kA, "next", 10);
  EXPECT_TRUE(store.Reserve(kB, "next", 10).ok());
}

TEST(SceneStoreTest, DeleteFreesOnlyTheOwnersScene) {
  SceneStore store(Limits(10, 1 << 20));
  ASSERT_FALSE(store.Reserve(kA, "cell", 10).value().Commit(Cloud(3)).has_value());
  Result<std::int64_t> not_theirs = store.Delete(kB, "cell");
  ASSERT_FALSE(not_theirs.ok());
  EXPECT_EQ(not_theirs.error().code, ErrorCode::kNotFound);
  EXPECT_TRUE(store.Find(kA, "cell").ok());
  Result<std::int64_t> freed = store.Delete(kA, "cell");
  ASSERT_TRUE(freed.ok());
  EXPECT_EQ(*freed, SceneStore::FootprintBytes(*Cloud(3)));
  EXPECT_EQ(store.used_bytes(), 0);
  EXPECT_EQ(store.scene_count(), 0u);
  EXPECT_EQ(store.Delete(kA, "cell").error().code, ErrorCode::kNotFound);
}

TEST(SceneStoreTest, ScenesExpireAfterTheTtl) {
  SceneStoreLimits limits = Limits(1, 1 << 20);
  limits.ttl_s = 60;
  auto now = std::chrono::steady_clock::time_point{};
  SceneStore store(limits, [&now] { return now; });
  ASSERT_FALSE(store.Reserve(kA, "cell", 10).value().Commit(Cloud(3)).has_value());
  now += std::chrono::seconds(59);
  EXPECT_TRUE(store.Find(kA, "cell").ok());
  now += std::chrono::seconds(2);
  Result<std::shared_ptr<const PointCloud>> gone = store.Find(kA, "cell");
  ASSERT_FALSE(gone.ok());
  EXPECT_EQ(gone.error().code, ErrorCode::kNotFound);
  EXPECT_EQ(store.used_bytes(), 0);                  // its memory is counted free again
  EXPECT_TRUE(store.Reserve(kB, "other", 10).ok());  // and its slot
}

TEST(SceneStoreTest, ZeroTtlKeepsScenes) {
  SceneStoreLimits limits = Limits(1, 1 << 20);
  limits.ttl_s = 0;
  auto now = std::chrono::steady_clock::time_point{};
  SceneStore store(limits, [&now] { return now; });
  ASSERT_FALSE(store.Reserve(kA, "cell", 10).value().Commit(Cloud(3)).has_value());
  now += std::chrono::hours(24 * 365);
  EXPECT_TRUE(store.Find(kA, "cell").ok());
}

TEST(SceneStoreTest, OneClientCannotTakeMoreThanItsShare) {
  SceneStoreLimits limits = Limits(10, 1000);
  limits.max_bytes_per_client = 600;
  SceneStore store(limits);
  Result<SceneStore::Reservation> a = store.Reserve(kA, "a", 500);
  ASSERT_TRUE(a.ok());
  Result<SceneStore::Reservation> more = store.Reserve(kA, "b", 200);
  ASSERT_FALSE(more.ok());
  EXPECT_EQ(more.error().code, ErrorCode::kResourceExhausted);
  EXPECT_EQ(more.error().field, "scene_store.max_bytes_per_client");
  EXPECT_TRUE(store.Reserve(kB, "b", 200).ok());  // another client still fits
}

}  // namespace
}  // namespace graspd::server

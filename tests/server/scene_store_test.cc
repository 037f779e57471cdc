// SceneStore: reservations, limits without eviction, visibility only on commit.
#include <gtest/gtest.h>

#include "server/scenes/scene_store.h"

namespace graspd::server {
namespace {

std::shared_ptr<const PointCloud> Cloud(std::size_t n) {
  return std::make_shared<const PointCloud>(
      PointCloud::Unorganized(std::vector<Eigen::Vector3f>(n, Eigen::Vector3f::Zero()), "f"));
}

SceneStoreLimits Limits(std::int64_t scenes, std::int64_t bytes) {
  SceneStoreLimits l;
  l.max_scenes = scenes;
  l.max_total_bytes = bytes;
  return l;
}

TEST(SceneStoreTest, CommittedSceneIsFoundAndShared) {
  SceneStore store(Limits(4, 1 << 20));
  Result<SceneStore::Reservation> r = store.Reserve("a", 100);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(store.Find("a").ok());  // not visible while uploading
  auto cloud = Cloud(10);
  ASSERT_FALSE(r->Commit(cloud).has_value());
  Result<std::shared_ptr<const PointCloud>> found = store.Find("a");
  ASSERT_TRUE(found.ok());
  EXPECT_EQ(found->get(), cloud.get());  // no copy, no re-parse
  EXPECT_EQ(store.used_bytes(), SceneStore::FootprintBytes(*cloud));
}

TEST(SceneStoreTest, DroppedReservationLeavesNothing) {
  SceneStore store(Limits(1, 1000));
  { ASSERT_TRUE(store.Reserve("a", 500).ok()); }
  EXPECT_EQ(store.used_bytes(), 0);
  EXPECT_EQ(store.scene_count(), 0u);
  Result<std::shared_ptr<const PointCloud>> missing = store.Find("a");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kNotFound);
  EXPECT_EQ(missing.error().field, "scene_name");
  EXPECT_TRUE(store.Reserve("b", 500).ok());  // the slot is free again
}

TEST(SceneStoreTest, FullStoreRefusesAndKeepsOldScenes) {
  SceneStore store(Limits(1, 1 << 20));
  ASSERT_FALSE(store.Reserve("old", 10).value().Commit(Cloud(1)).has_value());
  Result<SceneStore::Reservation> r = store.Reserve("new", 10);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kResourceExhausted);
  EXPECT_TRUE(store.Find("old").ok());
  EXPECT_TRUE(store.Reserve("old", 10).ok());  // replacing needs no new slot
}

TEST(SceneStoreTest, ByteLimitCountsReservationsAndParsedClouds) {
  SceneStore store(Limits(10, 1000));
  Result<SceneStore::Reservation> a = store.Reserve("a", 600);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(store.Reserve("b", 600).error().code, ErrorCode::kResourceExhausted);
  // A parsed cloud larger than the limit is refused at commit and not stored.
  MaybeError e = a->Commit(Cloud(1000));  // 12000 bytes
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->code, ErrorCode::kResourceExhausted);
  EXPECT_FALSE(store.Find("a").ok());
  EXPECT_EQ(store.used_bytes(), 0);
}

TEST(SceneStoreTest, ConcurrentUploadOfOneNameIsRefused) {
  SceneStore store(Limits(10, 1000));
  Result<SceneStore::Reservation> a = store.Reserve("a", 10);
  ASSERT_TRUE(a.ok());
  Result<SceneStore::Reservation> again = store.Reserve("a", 10);
  ASSERT_FALSE(again.ok());
  EXPECT_EQ(again.error().code, ErrorCode::kFailedPrecondition);
}

TEST(SceneStoreTest, CommitReplacesAndFreesTheOldScene) {
  SceneStore store(Limits(10, 1 << 20));
  ASSERT_FALSE(store.Reserve("a", 10).value().Commit(Cloud(100)).has_value());
  ASSERT_FALSE(store.Reserve("a", 10).value().Commit(Cloud(5)).has_value());
  EXPECT_EQ(store.scene_count(), 1u);
  EXPECT_EQ(store.Find("a").value()->size(), 5u);
  EXPECT_EQ(store.used_bytes(), SceneStore::FootprintBytes(*Cloud(5)));
}

}  // namespace
}  // namespace graspd::server

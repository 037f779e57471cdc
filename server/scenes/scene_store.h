#pragma once
// Uploaded scenes by owner and name, kept as parsed clouds so planning on a
// name never re-parses. The owner is the uploading client's identity
// (ClientIdentity: its token's name, else its address); each owner has its own
// names, so another client can neither find, replace nor delete a scene: for
// it the name does not exist (NOT_FOUND, the same words as for a name nobody
// uploaded). Only complete, parsed scenes are visible: an upload first takes a
// Reservation (counting against the limits while bytes arrive) and commits the
// parsed cloud at the end; a reservation dropped uncommitted leaves nothing
// behind. A scene is dropped scene_store.ttl_s after its commit (by whichever
// call sees it first) or by Delete. When a limit is hit the store refuses
// (RESOURCE_EXHAUSTED naming the scene_store.* key); it never evicts. An owner
// committing a name it has replaces that scene. Thread-safe.

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <utility>

#include "core/cloud/point_cloud.h"
#include "core/common/result.h"
#include "server/config/server_config.h"

namespace graspd::server {

class SceneStore {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;

  class Reservation {
   public:
    Reservation(Reservation&& other) noexcept;
    Reservation& operator=(Reservation&&) = delete;
    Reservation(const Reservation&) = delete;
    ~Reservation();

    // Makes `cloud` visible to the owner under name(); the reservation is spent
    // either way. RESOURCE_EXHAUSTED when the parsed cloud does not fit a byte limit.
    MaybeError Commit(std::shared_ptr<const PointCloud> cloud);
    const std::string& name() const { return key_.second; }

   private:
    friend class SceneStore;
    using Key = std::pair<std::string, std::string>;  // owner, name
    Reservation(SceneStore* store, Key key, std::int64_t bytes);
    SceneStore* store_;  // null once spent or moved from
    Key key_;
    std::int64_t bytes_;
  };

  // `now` is the clock of the TTL (tests pass their own).
  explicit SceneStore(SceneStoreLimits limits, Clock now = std::chrono::steady_clock::now);

  // Holds `bytes` (the declared upload size) and a scene slot for `owner`'s
  // `name`. RESOURCE_EXHAUSTED over a limit; FAILED_PRECONDITION while the same
  // owner's upload of that name is in progress.
  Result<Reservation> Reserve(const std::string& owner, const std::string& name,
                              std::int64_t bytes);

  // NOT_FOUND (field "scene_name") unless `owner` has a complete scene `name`.
  Result<std::shared_ptr<const PointCloud>> Find(const std::string& owner,
                                                 const std::string& name) const;

  // Removes `owner`'s scene `name` and returns the bytes it held (planning
  // calls already using it keep their copy). NOT_FOUND as Find.
  Result<std::int64_t> Delete(const std::string& owner, const std::string& name);

  std::size_t scene_count() const;
  std::int64_t used_bytes() const;  // stored + reserved

  // Memory a parsed cloud holds, as counted against the byte limits.
  static std::int64_t FootprintBytes(const PointCloud& cloud);

 private:
  using Key = Reservation::Key;
  struct Entry {
    std::shared_ptr<const PointCloud> cloud;
    std::int64_t bytes = 0;
    std::chrono::steady_clock::time_point expires;  // max() without a TTL
  };
  void Release(const Key& key, std::int64_t bytes);
  MaybeError CommitReserved(const Key& key, std::int64_t reserved_bytes,
                            std::shared_ptr<const PointCloud> cloud);
  // Drops expired scenes. Under mu_.
  void DropExpired() const;
  std::int64_t OwnerBytes(const std::string& owner) const;                 // under mu_
  void AddOwnerBytes(const std::string& owner, std::int64_t delta) const;  // under mu_

  const SceneStoreLimits limits_;
  const Clock now_;
  mutable std::mutex mu_;
  // Expiry changes what a const Find sees, so the maps are mutable.
  mutable std::map<Key, Entry> scenes_;
  std::set<Key> uploading_;
  mutable std::map<std::string, std::int64_t> owner_bytes_;  // stored + reserved per owner
  mutable std::int64_t stored_bytes_ = 0;
  std::int64_t reserved_bytes_ = 0;
};

}  // namespace graspd::server

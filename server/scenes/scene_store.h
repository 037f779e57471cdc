#pragma once
// Uploaded scenes by name, kept as parsed clouds so planning on a name never
// re-parses. Only complete, parsed scenes are visible: an upload first takes a
// Reservation (counting against the limits while bytes arrive) and commits the
// parsed cloud at the end; a reservation dropped uncommitted leaves nothing
// behind. When a limit is hit the store refuses (RESOURCE_EXHAUSTED); it never
// evicts. Committing a name that exists replaces that scene. Thread-safe.

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "core/cloud/point_cloud.h"
#include "core/common/result.h"
#include "server/config/server_config.h"

namespace graspd::server {

class SceneStore {
 public:
  class Reservation {
   public:
    Reservation(Reservation&& other) noexcept;
    Reservation& operator=(Reservation&&) = delete;
    Reservation(const Reservation&) = delete;
    ~Reservation();

    // Makes `cloud` visible under name(); the reservation is spent either way.
    // RESOURCE_EXHAUSTED when the parsed cloud does not fit the byte limit.
    MaybeError Commit(std::shared_ptr<const PointCloud> cloud);
    const std::string& name() const { return name_; }

   private:
    friend class SceneStore;
    Reservation(SceneStore* store, std::string name, std::int64_t bytes);
    SceneStore* store_;  // null once spent or moved from
    std::string name_;
    std::int64_t bytes_;
  };

  explicit SceneStore(SceneStoreLimits limits);

  // Holds `bytes` (the declared upload size) and a scene slot for `name`.
  // RESOURCE_EXHAUSTED over a limit; FAILED_PRECONDITION while another upload of
  // the same name is in progress.
  Result<Reservation> Reserve(const std::string& name, std::int64_t bytes);

  // NOT_FOUND (field "scene_name") for a name with no complete scene.
  Result<std::shared_ptr<const PointCloud>> Find(const std::string& name) const;

  std::size_t scene_count() const;
  std::int64_t used_bytes() const;  // stored + reserved

  // Memory a parsed cloud holds, as counted against max_total_bytes.
  static std::int64_t FootprintBytes(const PointCloud& cloud);

 private:
  struct Entry {
    std::shared_ptr<const PointCloud> cloud;
    std::int64_t bytes = 0;
  };
  void Release(const std::string& name, std::int64_t bytes);
  MaybeError CommitReserved(const std::string& name, std::int64_t reserved_bytes,
                            std::shared_ptr<const PointCloud> cloud);

  const SceneStoreLimits limits_;
  mutable std::mutex mu_;
  std::map<std::string, Entry> scenes_;
  std::set<std::string> uploading_;
  std::int64_t stored_bytes_ = 0;
  std::int64_t reserved_bytes_ = 0;
};

}  // namespace graspd::server

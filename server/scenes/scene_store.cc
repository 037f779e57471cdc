#include "server/scenes/scene_store.h"

#include <utility>

namespace graspd::server {
namespace {

Error NotFound(const std::string& name) {
  // The same words whether nobody or another client uploaded `name`.
  return Error{ErrorCode::kNotFound, "scene_name", "no uploaded scene named '" + name + "'"};
}

Error Full(const char* key, const std::string& why) {
  return Error{ErrorCode::kResourceExhausted, key, why};
}

}  // namespace

SceneStore::Reservation::Reservation(SceneStore* store, Key key, std::int64_t bytes)
    : store_(store), key_(std::move(key)), bytes_(bytes) {}

SceneStore::Reservation::Reservation(Reservation&& other) noexcept
    : store_(std::exchange(other.store_, nullptr)),
      key_(std::move(other.key_)),
      bytes_(other.bytes_) {}

SceneStore::Reservation::~Reservation() {
  if (store_ != nullptr) store_->Release(key_, bytes_);
}

MaybeError SceneStore::Reservation::Commit(std::shared_ptr<const PointCloud> cloud) {
  SceneStore* store = std::exchange(store_, nullptr);
  if (store == nullptr) return Error{ErrorCode::kInternal, "", "reservation already spent"};
  return store->CommitReserved(key_, bytes_, std::move(cloud));
}

SceneStore::SceneStore(SceneStoreLimits limits, Clock now)
    : limits_(limits), now_(std::move(now)) {}

void SceneStore::DropExpired() const {
  const auto now = now_();
  for (auto it = scenes_.begin(); it != scenes_.end();) {
    if (it->second.expires > now) {
      ++it;
      continue;
    }
    stored_bytes_ -= it->second.bytes;
    AddOwnerBytes(it->first.first, -it->second.bytes);
    it = scenes_.erase(it);
  }
}

void SceneStore::AddOwnerBytes(const std::string& owner, std::int64_t delta) const {
  auto it = owner_bytes_.try_emplace(owner, 0).first;
  it->second += delta;
  if (it->second == 0) owner_bytes_.erase(it);  // owners come and go: keep no empty entries
}

std::int64_t SceneStore::OwnerBytes(const std::string& owner) const {
  auto it = owner_bytes_.find(owner);
  return it == owner_bytes_.end() ? 0 : it->second;
}

Result<SceneStore::Reservation> SceneStore::Reserve(const std::string& owner,
                                                    const std::string& name, std::int64_t bytes) {
  std::lock_guard lock(mu_);
  DropExpired();
  Key key{owner, name};
  if (uploading_.contains(key)) {
    return Error{ErrorCode::kFailedPrecondition, "header.scene_name",
                 "an upload of '" + name + "' is already in progress"};
  }
  const bool replaces = scenes_.contains(key);
  const auto slots = static_cast<std::int64_t>(scenes_.size() + uploading_.size());
  if (!replaces && slots >= limits_.max_scenes) {
    return Full("scene_store.max_scenes",
                "scene store full (" + std::to_string(limits_.max_scenes) + " scenes)");
  }
  if (stored_bytes_ + reserved_bytes_ + bytes > limits_.max_total_bytes) {
    return Full("scene_store.max_total_bytes",
                "scene store full: " + std::to_string(bytes) + " bytes do not fit, " +
                    std::to_string(stored_bytes_ + reserved_bytes_) + " of " +
                    std::to_string(limits_.max_total_bytes) + " in use");
  }
  if (OwnerBytes(owner) + bytes > limits_.max_bytes_per_client) {
    return Full("scene_store.max_bytes_per_client",
                std::to_string(bytes) +
                    " bytes do not fit this client's share: " + std::to_string(OwnerBytes(owner)) +
                    " of " + std::to_string(limits_.max_bytes_per_client) +
                    " in use (DeleteScene frees scenes)");
  }
  uploading_.insert(key);
  reserved_bytes_ += bytes;
  AddOwnerBytes(owner, bytes);
  return Reservation(this, std::move(key), bytes);
}

void SceneStore::Release(const Key& key, std::int64_t bytes) {
  std::lock_guard lock(mu_);
  uploading_.erase(key);
  reserved_bytes_ -= bytes;
  AddOwnerBytes(key.first, -bytes);
}

MaybeError SceneStore::CommitReserved(const Key& key, std::int64_t reserved_bytes,
                                      std::shared_ptr<const PointCloud> cloud) {
  const std::int64_t bytes = FootprintBytes(*cloud);
  std::lock_guard lock(mu_);
  DropExpired();
  uploading_.erase(key);
  reserved_bytes_ -= reserved_bytes;
  AddOwnerBytes(key.first, -reserved_bytes);
  auto existing = scenes_.find(key);
  const std::int64_t freed = existing == scenes_.end() ? 0 : existing->second.bytes;
  if (stored_bytes_ - freed + reserved_bytes_ + bytes > limits_.max_total_bytes) {
    return Full("scene_store.max_total_bytes",
                "scene store full: the parsed scene needs " + std::to_string(bytes) + " bytes, " +
                    std::to_string(stored_bytes_ + reserved_bytes_) + " of " +
                    std::to_string(limits_.max_total_bytes) + " in use");
  }
  if (OwnerBytes(key.first) - freed + bytes > limits_.max_bytes_per_client) {
    return Full("scene_store.max_bytes_per_client",
                "the parsed scene needs " + std::to_string(bytes) + " bytes, " +
                    std::to_string(OwnerBytes(key.first)) + " of this client's " +
                    std::to_string(limits_.max_bytes_per_client) + " in use");
  }
  stored_bytes_ += bytes - freed;
  AddOwnerBytes(key.first, bytes - freed);
  const auto expires = limits_.ttl_s > 0 ? now_() + std::chrono::seconds(limits_.ttl_s)
                                         : std::chrono::steady_clock::time_point::max();
  scenes_[key] = Entry{std::move(cloud), bytes, expires};
  return std::nullopt;
}

Result<std::shared_ptr<const PointCloud>> SceneStore::Find(const std::string& owner,
                                                           const std::string& name) const {
  std::lock_guard lock(mu_);
  DropExpired();
  auto it = scenes_.find(Key{owner, name});
  if (it == scenes_.end()) return NotFound(name);
  return it->second.cloud;
}

Result<std::int64_t> SceneStore::Delete(const std::string& owner, const std::string& name) {
  std::lock_guard lock(mu_);
  DropExpired();
  auto it = scenes_.find(Key{owner, name});
  if (it == scenes_.end()) return NotFound(name);
  const std::int64_t bytes = it->second.bytes;
  stored_bytes_ -= bytes;
  AddOwnerBytes(owner, -bytes);
  scenes_.erase(it);
  return bytes;
}

std::size_t SceneStore::scene_count() const {
  std::lock_guard lock(mu_);
  DropExpired();
  return scenes_.size();
}

std::int64_t SceneStore::used_bytes() const {
  std::lock_guard lock(mu_);
  DropExpired();
  return stored_bytes_ + reserved_bytes_;
}

std::int64_t SceneStore::FootprintBytes(const PointCloud& cloud) {
  return static_cast<std::int64_t>(
      cloud.points.size() * sizeof(Eigen::Vector3f) + cloud.colors.size() * sizeof(Rgb) +
      cloud.normals.size() * sizeof(Eigen::Vector3f) + cloud.frame_id.size());
}

}  // namespace graspd::server

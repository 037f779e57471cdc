#include "server/scenes/scene_store.h"

#include <utility>

namespace graspd::server {

SceneStore::Reservation::Reservation(SceneStore* store, std::string name, std::int64_t bytes)
    : store_(store), name_(std::move(name)), bytes_(bytes) {}

SceneStore::Reservation::Reservation(Reservation&& other) noexcept
    : store_(std::exchange(other.store_, nullptr)),
      name_(std::move(other.name_)),
      bytes_(other.bytes_) {}

SceneStore::Reservation::~Reservation() {
  if (store_ != nullptr) store_->Release(name_, bytes_);
}

MaybeError SceneStore::Reservation::Commit(std::shared_ptr<const PointCloud> cloud) {
  SceneStore* store = std::exchange(store_, nullptr);
  if (store == nullptr) return Error{ErrorCode::kInternal, "", "reservation already spent"};
  return store->CommitReserved(name_, bytes_, std::move(cloud));
}

SceneStore::SceneStore(SceneStoreLimits limits) : limits_(limits) {}

Result<SceneStore::Reservation> SceneStore::Reserve(const std::string& name, std::int64_t bytes) {
  std::lock_guard lock(mu_);
  if (uploading_.contains(name)) {
    return Error{ErrorCode::kFailedPrecondition, "header.scene_name",
                 "an upload of '" + name + "' is already in progress"};
  }
  const bool replaces = scenes_.contains(name);
  const auto slots = static_cast<std::int64_t>(scenes_.size() + uploading_.size());
  if (!replaces && slots >= limits_.max_scenes) {
    return Error{ErrorCode::kResourceExhausted, "scene_store",
                 "scene store full (" + std::to_string(limits_.max_scenes) + " scenes)"};
  }
  if (stored_bytes_ + reserved_bytes_ + bytes > limits_.max_total_bytes) {
    return Error{ErrorCode::kResourceExhausted, "scene_store",
                 "scene store full: " + std::to_string(bytes) + " bytes do not fit, " +
                     std::to_string(stored_bytes_ + reserved_bytes_) + " of " +
                     std::to_string(limits_.max_total_bytes) + " in use"};
  }
  uploading_.insert(name);
  reserved_bytes_ += bytes;
  return Reservation(this, name, bytes);
}

void SceneStore::Release(const std::string& name, std::int64_t bytes) {
  std::lock_guard lock(mu_);
  uploading_.erase(name);
  reserved_bytes_ -= bytes;
}

MaybeError SceneStore::CommitReserved(const std::string& name, std::int64_t reserved_bytes,
                                      std::shared_ptr<const PointCloud> cloud) {
  const std::int64_t bytes = FootprintBytes(*cloud);
  std::lock_guard lock(mu_);
  uploading_.erase(name);
  reserved_bytes_ -= reserved_bytes;
  auto existing = scenes_.find(name);
  const std::int64_t freed = existing == scenes_.end() ? 0 : existing->second.bytes;
  if (stored_bytes_ - freed + reserved_bytes_ + bytes > limits_.max_total_bytes) {
    return Error{ErrorCode::kResourceExhausted, "scene_store",
                 "scene store full: the parsed scene needs " + std::to_string(bytes) + " bytes, " +
                     std::to_string(stored_bytes_ + reserved_bytes_) + " of " +
                     std::to_string(limits_.max_total_bytes) + " in use"};
  }
  stored_bytes_ += bytes - freed;
  scenes_[name] = Entry{std::move(cloud), bytes};
  return std::nullopt;
}

Result<std::shared_ptr<const PointCloud>> SceneStore::Find(const std::string& name) const {
  std::lock_guard lock(mu_);
  auto it = scenes_.find(name);
  if (it == scenes_.end()) {
    return Error{ErrorCode::kNotFound, "scene_name", "no uploaded scene named '" + name + "'"};
  }
  return it->second.cloud;
}

std::size_t SceneStore::scene_count() const {
  std::lock_guard lock(mu_);
  return scenes_.size();
}

std::int64_t SceneStore::used_bytes() const {
  std::lock_guard lock(mu_);
  return stored_bytes_ + reserved_bytes_;
}

std::int64_t SceneStore::FootprintBytes(const PointCloud& cloud) {
  return static_cast<std::int64_t>(
      cloud.points.size() * sizeof(Eigen::Vector3f) + cloud.colors.size() * sizeof(Rgb) +
      cloud.normals.size() * sizeof(Eigen::Vector3f) + cloud.frame_id.size());
}

}  // namespace graspd::server

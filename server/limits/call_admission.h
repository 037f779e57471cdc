#pragma once
// Admission for a shared graspd (ServiceLimits, keys limits.*): how many calls
// one client may have open at once (max_in_flight_per_client, client =
// ClientIdentity), how many streaming sessions all clients may hold together
// (max_sessions), and a watchdog that ends a session whose client has been
// silent for session_idle_timeout_ms. Every admitted call holds a Ticket for
// its lifetime; destroying the Ticket releases what it counted. Refusals are
// RESOURCE_EXHAUSTED errors whose field names the limit's key. Thread-safe.

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_set>

#include <grpcpp/server_context.h>

#include "core/common/result.h"
#include "server/config/server_config.h"

namespace graspd::server {

class CallAdmission;

using IdleCallback = std::function<bool(const Error& idle)>;

// Counts of what admission refused or ended, and sessions open per kind.
struct AdmissionStats {
  std::map<std::string, std::int64_t> sessions_open;  // kind -> open sessions
  std::uint64_t rejected_max_sessions = 0;
  std::uint64_t rejected_max_in_flight_per_client = 0;
  std::uint64_t ended_idle = 0;  // sessions ended by session_idle_timeout_ms
};

// One admitted call. Movable; releases its counts when reset or destroyed.
class AdmissionTicket {
 public:
  AdmissionTicket() = default;  // admits nothing, releases nothing
  AdmissionTicket(AdmissionTicket&& other) noexcept;
  AdmissionTicket& operator=(AdmissionTicket&& other) noexcept;
  AdmissionTicket(const AdmissionTicket&) = delete;
  AdmissionTicket& operator=(const AdmissionTicket&) = delete;
  // StopIdleWatch, then reset.
  ~AdmissionTicket();

  // The client sent something: the idle clock starts again. Lock-free.
  void Touch();
  // Releases the counts and disarms the idle watch; never blocks on the idle
  // callback, so the callback itself and code holding the caller's locks may
  // call it (release before Finish, so the client's next call is admitted).
  // Idempotent.
  void reset();
  // Disarms the idle watch and, when its callback is running on another
  // thread, waits for it to return. Call before the call's state is destroyed
  // (OnDone), with none of the locks the callback takes held.
  void StopIdleWatch();

  struct IdleWatch;

 private:
  friend class CallAdmission;

  using IdleCallback = std::function<bool(const Error& idle)>;
  CallAdmission* owner_ = nullptr;
  std::string client_;
  std::string kind_;  // "" for a call that is not a session
  std::shared_ptr<IdleWatch> watch_;
};

class CallAdmission {
 public:
  explicit CallAdmission(const ServiceLimits& limits);
  // Stops the watchdog. Every Ticket must be gone by then.
  ~CallAdmission();
  CallAdmission(const CallAdmission&) = delete;
  CallAdmission& operator=(const CallAdmission&) = delete;

  // A call that is not a session: counts against max_in_flight_per_client.
  Result<AdmissionTicket> AdmitCall(const grpc::ServerContextBase& context);
  // A streaming session of `kind` (e.g. "UploadScene"): also counts against
  // max_sessions. A non-empty `on_idle` runs on the watchdog thread with the
  // DEADLINE_EXCEEDED error naming limits.session_idle_timeout_ms once nothing
  // was Touch()ed for that long; it ends the call and returns true, or returns
  // false when the call is busy on the server's side (watched again from now).
  Result<AdmissionTicket> AdmitSession(const grpc::ServerContextBase& context,
                                       const std::string& kind, IdleCallback on_idle);

  AdmissionStats stats() const;

 private:
  friend class AdmissionTicket;
  Result<AdmissionTicket> Admit(const std::string& client, const std::string& kind,
                                IdleCallback on_idle);
  void Release(AdmissionTicket& ticket);
  void WatchdogLoop();

  const ServiceLimits limits_;
  mutable std::mutex mu_;
  std::condition_variable stop_cv_;
  bool stopping_ = false;
  std::map<std::string, int> in_flight_;  // client -> open calls
  int sessions_ = 0;
  AdmissionStats stats_;
  std::unordered_set<std::shared_ptr<AdmissionTicket::IdleWatch>> watched_;
  std::thread watchdog_;
};

}  // namespace graspd::server

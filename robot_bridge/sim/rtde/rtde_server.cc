#include "robot_bridge/sim/rtde/rtde_server.h"

#include <array>
#include <cmath>
#include <condition_variable>
#include <map>
#include <vector>

#include "robot_bridge/ur/rtde/rtde_data.h"

namespace graspd::ur {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;
using std::chrono::nanoseconds;

constexpr milliseconds kPollInterval{100};  // how often idle threads look at the stop flags
constexpr std::uint8_t kOutputRecipeId = 1;
// A tick at most this late is still sent (a scheduling stall on a loaded
// host, where the simulator is not a real-time process); beyond it the ticks
// are skipped.
constexpr nanoseconds kMaxLag{100'000'000};

}  // namespace

struct RtdeServer::Session {
  net::TcpStream stream;
  std::atomic<bool> closed{false};
  std::atomic<bool> reader_done{false};
  std::atomic<bool> sender_done{false};

  std::mutex mu;  // guards the fields below and orders every write on the stream
  std::condition_variable cv;
  std::uint16_t protocol_version = 1;  // until the client negotiates 2
  bool streaming = false;
  std::vector<std::string> output_names;
  nanoseconds period{8'000'000};
  Clock::time_point next_tick;
  std::map<std::uint8_t, std::vector<rtde::DataType>> input_recipes;
  std::map<std::uint8_t, std::vector<rtde::Value>> input_values;

  std::thread reader;
  std::thread sender;

  // Wakes both threads; safe while the sender is blocked in a write.
  void Close() {
    stream.Shutdown();
    closed.store(true);
    std::lock_guard<std::mutex> lock(mu);
    cv.notify_all();
  }
  MaybeError WriteLocked(rtde::PackageType type, std::span<const std::uint8_t> payload) {
    return stream.WriteAll(rtde::EncodePackage(type, payload));
  }
  MaybeError TextLocked(const std::string& message, rtde::TextLevel level) {
    return WriteLocked(rtde::PackageType::kTextMessage,
                       rtde::EncodeTextMessage({message, "RTDE", level}));
  }
};

RtdeServer::RtdeServer(SimulatedUrArm& arm) : arm_(arm) {}

Result<std::unique_ptr<RtdeServer>> RtdeServer::Start(SimulatedUrArm& arm, const std::string& host,
                                                      std::uint16_t port) {
  auto listener = net::TcpListener::Bind(host, port);
  if (!listener.ok()) return listener.error();
  std::unique_ptr<RtdeServer> server(new RtdeServer(arm));
  server->listener_ = std::move(*listener);
  server->port_ = server->listener_.port();
  server->accept_thread_ = std::thread([s = server.get()] { s->AcceptLoop(); });
  return server;
}

RtdeServer::~RtdeServer() {
  stopping_.store(true);
  if (accept_thread_.joinable()) accept_thread_.join();
  listener_.Close();
  std::lock_guard<std::mutex> lock(sessions_mu_);
  for (auto& session : sessions_) session->Close();
  for (auto& session : sessions_) {
    session->reader.join();
    session->sender.join();
  }
  sessions_.clear();
}

void RtdeServer::DropConnections() {
  std::lock_guard<std::mutex> lock(sessions_mu_);
  for (auto& session : sessions_) session->Close();
}

std::size_t RtdeServer::connections() {
  std::lock_guard<std::mutex> lock(sessions_mu_);
  ReapFinishedLocked();
  return sessions_.size();
}

void RtdeServer::ReapFinishedLocked() {
  for (auto it = sessions_.begin(); it != sessions_.end();) {
    if ((*it)->reader_done.load() && (*it)->sender_done.load()) {
      (*it)->reader.join();
      (*it)->sender.join();
      it = sessions_.erase(it);
    } else {
      ++it;
    }
  }
}

void RtdeServer::AcceptLoop() {
  while (!stopping_.load()) {
    auto stream = listener_.Accept(kPollInterval);
    std::lock_guard<std::mutex> lock(sessions_mu_);
    ReapFinishedLocked();
    if (!stream.ok() || stopping_.load()) continue;
    auto session = std::make_unique<Session>();
    session->stream = std::move(*stream);
    Session* s = session.get();
    s->reader = std::thread([this, s] { Read(*s); });
    s->sender = std::thread([this, s] { Send(*s); });
    sessions_.push_back(std::move(session));
  }
}

void RtdeServer::Read(Session& s) {
  rtde::PackageParser parser;
  std::array<std::uint8_t, 4096> chunk;
  bool ok = true;
  while (ok && !s.closed.load() && !stopping_.load()) {
    auto n = s.stream.ReadSome(chunk.data(), chunk.size(), kPollInterval);
    if (!n.ok()) {
      ok = n.error().code == ErrorCode::kDeadlineExceeded;
      continue;
    }
    parser.Feed(std::span<const std::uint8_t>(chunk.data(), *n));
    for (;;) {
      auto package = parser.Next();
      if (!package.ok()) {
        ok = false;  // a corrupt size field: the stream cannot be resynchronised
        break;
      }
      if (!package->has_value()) break;
      std::lock_guard<std::mutex> lock(s.mu);
      if (Handle(s, **package)) {
        ok = false;
        break;
      }
    }
  }
  s.Close();
  s.reader_done.store(true);
}

MaybeError RtdeServer::Handle(Session& s, const rtde::Package& package) {
  using rtde::PackageType;
  switch (package.type) {
    case PackageType::kRequestProtocolVersion: {
      auto version = rtde::DecodeProtocolVersionRequest(package.payload);
      const bool accepted = version.ok() && *version == rtde::kProtocolVersion;
      if (accepted) s.protocol_version = *version;
      return s.WriteLocked(package.type, rtde::EncodeAccepted(accepted));
    }
    case PackageType::kGetUrControlVersion:
      return s.WriteLocked(package.type,
                           rtde::EncodeControllerVersion(kSimulatedControllerVersion));
    case PackageType::kSetupOutputs: {
      rtde::SetupReply reply;
      auto request = rtde::DecodeOutputSetupRequest(package.payload);
      if (s.protocol_version != rtde::kProtocolVersion || !request.ok()) {
        if (auto e = s.TextLocked("Setup outputs needs protocol version 2 and a frequency",
                                  rtde::TextLevel::kError)) {
          return e;
        }
        return s.WriteLocked(package.type, rtde::EncodeSetupReply(reply));
      }
      bool all_found = true;
      for (const std::string& name : request->names) {
        auto type = rtde::OutputVariableType(name);
        all_found = all_found && type.has_value();
        reply.types.push_back(type ? rtde::DataTypeName(*type) : "NOT_FOUND");
      }
      const bool frequency_ok =
          request->frequency_hz > 0 && request->frequency_hz <= rtde::kMaxFrequencyHz;
      if (!frequency_ok) {
        if (auto e =
                s.TextLocked("Output frequency must be in (0, 500] Hz", rtde::TextLevel::kError)) {
          return e;
        }
      }
      if (all_found && frequency_ok && !request->names.empty() && !s.streaming) {
        reply.recipe_id = kOutputRecipeId;
        s.output_names = request->names;
        s.period = nanoseconds(std::llround(1e9 / request->frequency_hz));
      }
      return s.WriteLocked(package.type, rtde::EncodeSetupReply(reply));
    }
    case PackageType::kSetupInputs: {
      rtde::SetupReply reply;
      std::vector<rtde::DataType> types;
      const std::vector<std::string> names = rtde::DecodeInputSetupRequest(package.payload);
      for (const std::string& name : names) {
        auto type = rtde::InputVariableType(name);
        if (type) types.push_back(*type);
        reply.types.push_back(type ? rtde::DataTypeName(*type) : "NOT_FOUND");
      }
      if (!names.empty() && types.size() == names.size() && s.input_recipes.size() < 255) {
        reply.recipe_id = static_cast<std::uint8_t>(s.input_recipes.size() + 1);
        s.input_recipes[reply.recipe_id] = std::move(types);
      }
      return s.WriteLocked(package.type, rtde::EncodeSetupReply(reply));
    }
    case PackageType::kStart: {
      const bool accepted = !s.output_names.empty();
      if (accepted && !s.streaming) {
        s.streaming = true;
        // The first tick on the controller's period grid after now.
        const auto since = Clock::now() - start_;
        const auto ticks = since / s.period + 1;
        s.next_tick = start_ + ticks * s.period;
        s.cv.notify_all();
      }
      return s.WriteLocked(package.type, rtde::EncodeAccepted(accepted));
    }
    case PackageType::kPause:
      s.streaming = false;
      return s.WriteLocked(package.type, rtde::EncodeAccepted(true));
    case PackageType::kDataPackage: {
      std::uint8_t recipe_id = package.payload.empty() ? 0 : package.payload[0];
      auto recipe = s.input_recipes.find(recipe_id);
      if (recipe == s.input_recipes.end()) {
        return s.TextLocked("Unknown input recipe " + std::to_string(recipe_id),
                            rtde::TextLevel::kError);
      }
      auto values = rtde::DecodeDataPackage(package.payload, recipe->second, &recipe_id);
      if (!values.ok()) return s.TextLocked(values.error().message, rtde::TextLevel::kError);
      s.input_values[recipe_id] = std::move(*values);
      return std::nullopt;
    }
    case PackageType::kTextMessage:
      return std::nullopt;  // a client's log line
  }
  return s.TextLocked("Unknown package type " + std::to_string(static_cast<int>(package.type)),
                      rtde::TextLevel::kError);
}

void RtdeServer::Send(Session& s) {
  std::unique_lock<std::mutex> lock(s.mu);
  while (!s.closed.load()) {
    if (!s.streaming) {
      s.cv.wait_for(lock, kPollInterval);
      continue;
    }
    if (Clock::now() < s.next_tick) {
      s.cv.wait_until(lock, s.next_tick);  // the steady timer: sleep until the tick
      continue;
    }
    if (paused_.load()) {  // fault injection: the link stays up, the packages stop
      s.next_tick += s.period;
      continue;
    }
    UrState state = arm_.Snapshot();
    state.timestamp_s = std::chrono::duration<double>(s.next_tick - start_).count();
    std::vector<rtde::Value> values;
    values.reserve(s.output_names.size());
    for (const std::string& name : s.output_names) {
      values.push_back(rtde::OutputValueFromState(name, state));
    }
    if (s.WriteLocked(rtde::PackageType::kDataPackage,
                      rtde::EncodeDataPackage(kOutputRecipeId, values))) {
      break;
    }
    s.next_tick += s.period;
    const auto now = Clock::now();
    if (now - s.next_tick > kMaxLag) {
      // A stall: skip the missed ticks (the real controller drops packages
      // when it lacks resources) instead of sending the backlog as a burst.
      s.next_tick += ((now - s.next_tick) / s.period + 1) * s.period;
    }
  }
  lock.unlock();
  s.Close();
  s.sender_done.store(true);
}

void RtdeServer::PauseSending(bool paused) { paused_.store(paused); }

}  // namespace graspd::ur

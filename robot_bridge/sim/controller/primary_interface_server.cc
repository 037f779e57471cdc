#include "robot_bridge/sim/controller/primary_interface_server.h"

#include <cstdio>

namespace graspd::ur {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

bool StartsProgram(const std::string& line) {
  return (line.rfind("def ", 0) == 0 || line.rfind("sec ", 0) == 0) && !line.empty() &&
         line.find("):") != std::string::npos;
}

}  // namespace

Result<std::vector<std::string>> UrScriptCollector::Append(std::string_view text) {
  std::vector<std::string> scripts;
  for (char c : text) {
    if (c != '\n') {
      line_.push_back(c);
      if (line_.size() + program_.size() > kMaxPendingBytes) {
        return Error{ErrorCode::kResourceExhausted, "urscript",
                     "more than 1 MiB without a complete program"};
      }
      continue;
    }
    if (!line_.empty() && line_.back() == '\r') line_.pop_back();
    if (in_program_) {
      program_ += line_ + "\n";
      if (line_ == "end") {
        scripts.push_back(std::move(program_));
        program_.clear();
        in_program_ = false;
      }
    } else if (StartsProgram(line_)) {
      program_ = line_ + "\n";
      in_program_ = true;
    } else if (line_.find_first_not_of(" \t") != std::string::npos) {
      scripts.push_back(line_ + "\n");
    }
    line_.clear();
  }
  return scripts;
}

PrimaryInterfaceServer::PrimaryInterfaceServer(SimulatedUrArm& arm, PrimaryVersion version,
                                               ScriptHandler on_script, milliseconds state_period)
    : arm_(arm),
      version_(std::move(version)),
      on_script_(std::move(on_script)),
      state_period_(state_period) {}

Result<std::unique_ptr<PrimaryInterfaceServer>> PrimaryInterfaceServer::Start(
    SimulatedUrArm& arm, const std::string& host, std::uint16_t port, PrimaryVersion version,
    ScriptHandler on_script, milliseconds state_period) {
  GRASPD_CHECK(state_period.count() > 0);
  std::unique_ptr<PrimaryInterfaceServer> server(
      new PrimaryInterfaceServer(arm, std::move(version), std::move(on_script), state_period));
  Result<net::TcpListener> listener = net::TcpListener::Bind(host, port);
  if (!listener.ok()) return listener.error();
  server->listener_ = std::move(listener).value();
  server->port_ = server->listener_.port();
  PrimaryInterfaceServer* self = server.get();
  server->accept_thread_ = std::thread([self] { self->AcceptLoop(); });
  return server;
}

PrimaryInterfaceServer::~PrimaryInterfaceServer() {
  stopping_ = true;
  if (accept_thread_.joinable()) accept_thread_.join();
  std::lock_guard<std::mutex> lock(sessions_mu_);
  for (auto& session : sessions_) session->stream->Shutdown();
  for (auto& session : sessions_) {
    if (session->thread.joinable()) session->thread.join();
  }
}

void PrimaryInterfaceServer::AcceptLoop() {
  while (!stopping_) {
    Result<net::TcpStream> accepted = listener_.Accept(milliseconds(50));
    std::lock_guard<std::mutex> lock(sessions_mu_);
    for (auto it = sessions_.begin(); it != sessions_.end();) {  // reap finished clients
      if ((*it)->done) {
        (*it)->thread.join();
        it = sessions_.erase(it);
      } else {
        ++it;
      }
    }
    if (!accepted.ok() || stopping_) continue;
    auto session = std::make_unique<Session>();
    session->stream = std::make_shared<net::TcpStream>(std::move(accepted).value());
    Session* raw = session.get();
    sessions_.push_back(std::move(session));
    raw->thread = std::thread([this, raw] { Serve(*raw); });
  }
}

void PrimaryInterfaceServer::Serve(Session& session) {
  net::TcpStream& stream = *session.stream;
  UrScriptCollector collector;
  const UrState first = arm_.Snapshot();
  bool ok = !stream.WriteAll(
      EncodeVersionMessage(version_, static_cast<std::uint64_t>(first.timestamp_s * 1e6)));
  auto next_state = Clock::now();
  while (ok && !stopping_) {
    const auto now = Clock::now();
    if (now >= next_state) {
      PrimaryRobotState state = PrimaryStateFromUrState(arm_.Snapshot());
      if (stream.WriteAll(EncodeRobotState(state))) break;
      next_state += state_period_;
      if (next_state < now) next_state = now + state_period_;
      continue;
    }
    const auto wait =
        std::min(std::chrono::duration_cast<milliseconds>(next_state - now) + milliseconds(1),
                 milliseconds(50));
    char buffer[4096];
    Result<std::size_t> n =
        stream.ReadSome(reinterpret_cast<std::uint8_t*>(buffer), sizeof(buffer), wait);
    if (!n.ok()) {
      if (n.error().code == ErrorCode::kDeadlineExceeded) continue;
      break;
    }
    Result<std::vector<std::string>> scripts = collector.Append(std::string_view(buffer, *n));
    if (!scripts.ok()) {
      std::fprintf(stderr, "graspd-ur-sim: primary client dropped: %s\n",
                   scripts.error().ToString().c_str());
      break;
    }
    for (const std::string& script : *scripts) {
      if (on_script_) on_script_(script);
    }
  }
  stream.Shutdown();
  session.done = true;
}

void PrimaryInterfaceServer::DropConnections() {
  std::lock_guard<std::mutex> lock(sessions_mu_);
  for (auto& session : sessions_) session->stream->Shutdown();
}

std::size_t PrimaryInterfaceServer::connections() {
  std::lock_guard<std::mutex> lock(sessions_mu_);
  std::size_t open = 0;
  for (auto& session : sessions_) open += session->done ? 0 : 1;
  return open;
}

}  // namespace graspd::ur

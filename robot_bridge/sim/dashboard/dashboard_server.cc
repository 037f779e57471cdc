#include "robot_bridge/sim/dashboard/dashboard_server.h"

#include <algorithm>
#include <cctype>

#include "robot_bridge/sim/rtde/rtde_server.h"

namespace graspd::ur {
namespace {

using std::chrono::milliseconds;
constexpr milliseconds kPollInterval{100};
constexpr char kGreeting[] = "Connected: Universal Robots Dashboard Server";

std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string Trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

}  // namespace

struct DashboardServer::Session {
  net::TcpStream stream;
  std::atomic<bool> done{false};
  std::thread thread;
};

DashboardServer::DashboardServer(SimulatedUrArm& arm) : arm_(arm) {}

Result<std::unique_ptr<DashboardServer>> DashboardServer::Start(SimulatedUrArm& arm,
                                                                const std::string& host,
                                                                std::uint16_t port) {
  auto listener = net::TcpListener::Bind(host, port);
  if (!listener.ok()) return listener.error();
  std::unique_ptr<DashboardServer> server(new DashboardServer(arm));
  server->listener_ = std::move(*listener);
  server->port_ = server->listener_.port();
  server->accept_thread_ = std::thread([s = server.get()] { s->AcceptLoop(); });
  return server;
}

DashboardServer::~DashboardServer() {
  stopping_.store(true);
  if (accept_thread_.joinable()) accept_thread_.join();
  listener_.Close();
  std::lock_guard<std::mutex> lock(sessions_mu_);
  for (auto& session : sessions_) session->stream.Shutdown();
  for (auto& session : sessions_) session->thread.join();
  sessions_.clear();
}

void DashboardServer::DropConnections() {
  std::lock_guard<std::mutex> lock(sessions_mu_);
  for (auto& session : sessions_) session->stream.Shutdown();
}

void DashboardServer::AcceptLoop() {
  while (!stopping_.load()) {
    auto stream = listener_.Accept(kPollInterval);
    std::lock_guard<std::mutex> lock(sessions_mu_);
    for (auto it = sessions_.begin(); it != sessions_.end();) {
      if ((*it)->done.load()) {
        (*it)->thread.join();
        it = sessions_.erase(it);
      } else {
        ++it;
      }
    }
    if (!stream.ok() || stopping_.load()) continue;
    auto session = std::make_unique<Session>();
    session->stream = std::move(*stream);
    Session* s = session.get();
    s->thread = std::thread([this, s] { Serve(*s); });
    sessions_.push_back(std::move(session));
  }
}

void DashboardServer::Serve(Session& s) {
  bool open = !s.stream.WriteAll(std::string(kGreeting) + "\n");
  while (open && !stopping_.load()) {
    auto line = s.stream.ReadLine(kPollInterval);
    if (!line.ok()) {
      open = line.error().code == ErrorCode::kDeadlineExceeded;
      continue;
    }
    bool close = false;
    open = !s.stream.WriteAll(Reply(*line, &close) + "\n") && !close;
  }
  s.stream.Shutdown();
  s.done.store(true);
}

std::string DashboardServer::Reply(const std::string& raw, bool* close) {
  *close = false;
  const std::string line = Trim(raw);
  const std::string command = Lower(line);
  const UrState state = arm_.Snapshot();
  std::lock_guard<std::mutex> lock(program_mu_);
  std::string why;
  if (command == "power on") return arm_.PowerOn(&why) ? "Powering on" : why;
  if (command == "power off" || command == "shutdown") {
    arm_.PowerOff();
    program_state_ = ProgramState::kStopped;
    return command == "shutdown" ? "Shutting down" : "Powering off";
  }
  if (command == "brake release") return arm_.BrakeRelease(&why) ? "Brake releasing" : why;
  if (command == "unlock protective stop") {
    return arm_.UnlockProtectiveStop(&why) ? "Protective stop releasing" : why;
  }
  if (command == "close safety popup") return "closing safety popup";
  if (command == "close popup") return "closing popup";
  if (command == "robotmode") return std::string("Robotmode: ") + RobotModeName(state.robot_mode);
  if (command == "safetystatus") {
    return std::string("Safetystatus: ") + SafetyModeName(state.safety_mode);
  }
  if (command == "safetymode") {
    return std::string("Safetymode: ") + SafetyModeName(state.safety_mode);
  }
  if (command == "play") {
    const bool ready = state.robot_mode == RobotMode::kRunning &&
                       state.safety_mode == SafetyMode::kNormal && !loaded_program_.empty();
    if (!ready) return "Failed to execute: play";
    program_state_ = ProgramState::kPlaying;
    return "Starting program";
  }
  if (command == "stop") {
    arm_.StopProgram();
    program_state_ = ProgramState::kStopped;
    return "Stopped";
  }
  if (command == "pause") {
    if (program_state_ != ProgramState::kPlaying) return "Failed to execute: pause";
    arm_.StopMotion();
    program_state_ = ProgramState::kPaused;
    return "Pausing program";
  }
  const bool playing = program_state_ == ProgramState::kPlaying || state.program_running;
  if (command == "running") return playing ? "Program running: true" : "Program running: false";
  if (command == "programstate") {
    const char* name = playing                                   ? "PLAYING"
                       : program_state_ == ProgramState::kPaused ? "PAUSED"
                                                                 : "STOPPED";
    return std::string(name) + " " + loaded_program_.substr(loaded_program_.rfind('/') + 1);
  }
  if (command.rfind("load ", 0) == 0 && command.find("installation") != 5) {
    const std::string program = Trim(line.substr(5));
    if (program.size() < 5 || Lower(program.substr(program.size() - 4)) != ".urp") {
      return "File not found: " + program;
    }
    loaded_program_ = program;
    program_state_ = ProgramState::kStopped;
    return "Loading program: " + program;
  }
  if (command == "get loaded program") {
    return loaded_program_.empty() ? "No program loaded" : "Loaded program: " + loaded_program_;
  }
  if (command == "isprogramsaved") {
    return "true " + loaded_program_.substr(loaded_program_.rfind('/') + 1);
  }
  if (command == "polyscopeversion") {
    return "URSoftware " + kSimulatedControllerVersion.ToString() + " (Mar 22 2022)";
  }
  if (command == "get robot model") return "UR5";
  if (command == "is in remote control") return "true";
  if (command == "quit") {
    *close = true;
    return "Disconnected";
  }
  return "could not understand: '" + line + "'";
}

}  // namespace graspd::ur

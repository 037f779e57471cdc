#include "robot_bridge/sim/grippers/robotiq_2f_sim.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "robot_bridge/grippers/gripper_models.h"
#include "robot_bridge/grippers/robotiq_2f_protocol.h"

namespace graspd {
namespace {

constexpr std::size_t kMaxLineBytes = 1024;
constexpr net::Millis kPollPeriod{50};
const char kRejected[] = "?\n";

std::vector<std::string> Words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

bool ParseByte(const std::string& text, int* value) {
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return ec == std::errc() && end == text.data() + text.size() && *value >= 0 && *value <= 255;
}

}  // namespace

Robotiq2fSim::Robotiq2fSim(const Robotiq2fSimConfig& config, net::TcpListener listener,
                           double stroke_m)
    : config_(config),
      listener_(std::move(listener)),
      stroke_m_(stroke_m),
      epoch_(std::chrono::steady_clock::now()),
      fingers_(stroke_m, config.finger_speed_m_s, stroke_m) {}

Result<std::unique_ptr<Robotiq2fSim>> Robotiq2fSim::Start(const Robotiq2fSimConfig& config) {
  if (config.model != "2f85" && config.model != "2f140") {
    return InvalidArgument("model", "must be 2f85 or 2f140, got '" + config.model + "'");
  }
  Result<GripperRange> range = GripperRangeOf("robotiq_" + config.model);
  if (!range.ok()) return range.error();
  if (!(config.finger_speed_m_s > 0.0) || !std::isfinite(config.finger_speed_m_s)) {
    return InvalidArgument("finger_speed_m_s", "must be positive");
  }
  if (!(config.object_width_m >= 0.0) || !std::isfinite(config.object_width_m)) {
    return InvalidArgument("object_width_m", "must be 0 (none) or positive");
  }
  if (!(config.activation_time_s >= 0.0) || !std::isfinite(config.activation_time_s)) {
    return InvalidArgument("activation_time_s", "must be 0 or positive");
  }
  Result<net::TcpListener> listener = net::TcpListener::Bind(config.host, config.port);
  if (!listener.ok()) return listener.error();
  std::unique_ptr<Robotiq2fSim> sim(
      new Robotiq2fSim(config, std::move(listener).value(), range->max_width_m));
  sim->fingers_.SetObjectWidth(config.object_width_m, 0.0);
  sim->accept_thread_ = std::thread([s = sim.get()] { s->AcceptLoop(); });
  return sim;
}

Robotiq2fSim::~Robotiq2fSim() {
  stop_ = true;
  if (accept_thread_.joinable()) accept_thread_.join();
  std::lock_guard<std::mutex> lock(sessions_mutex_);
  for (Session& session : sessions_) session.stream->Shutdown();
  for (Session& session : sessions_) session.thread.join();
}

double Robotiq2fSim::NowS() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
}

void Robotiq2fSim::AcceptLoop() {
  while (!stop_) {
    Result<net::TcpStream> accepted = listener_.Accept(kPollPeriod);
    if (!accepted.ok()) continue;
    ++accepted_;
    auto stream = std::make_shared<net::TcpStream>(std::move(accepted).value());
    auto done = std::make_shared<std::atomic<bool>>(false);
    std::lock_guard<std::mutex> lock(sessions_mutex_);
    // Reap finished sessions so a long-running sim does not collect threads.
    for (auto it = sessions_.begin(); it != sessions_.end();) {
      if (it->done->load()) {
        it->thread.join();
        it = sessions_.erase(it);
      } else {
        ++it;
      }
    }
    Session session{std::thread(), stream, done};
    session.thread = std::thread([this, stream, done] {
      Serve(*stream);
      // Shutdown, not Close: other threads may Shutdown this stream at any
      // time; the descriptor closes when the session is reaped.
      stream->Shutdown();
      *done = true;
    });
    sessions_.push_back(std::move(session));
  }
}

void Robotiq2fSim::DropConnections() {
  std::lock_guard<std::mutex> lock(sessions_mutex_);
  for (Session& session : sessions_) session.stream->Shutdown();
}

void Robotiq2fSim::Serve(net::TcpStream& stream) {
  while (!stop_) {
    Result<std::string> line = stream.ReadLine(kPollPeriod, kMaxLineBytes);
    if (!line.ok()) {
      if (line.error().code == ErrorCode::kDeadlineExceeded) continue;
      return;  // closed, reset, or an endless line
    }
    ++requests_;
    const std::string reply = Answer(*line);
    if (!reply.empty() && stream.WriteAll(reply)) return;
  }
}

void Robotiq2fSim::Update() {
  const double now = NowS();
  fingers_.Advance(now);
  if (sta_ == robotiq::kStatusActivating &&
      now - activation_started_s_ >= config_.activation_time_s) {
    sta_ = robotiq::kStatusActive;
  }
}

std::string Robotiq2fSim::Answer(const std::string& line) {
  const std::vector<std::string> words = Words(line);
  if (words.empty()) return "";
  if (words[0] == "SET") return Set(words);
  if (words[0] == "GET" && words.size() == 2) return Get(words[1]);
  return kRejected;
}

std::string Robotiq2fSim::Set(const std::vector<std::string>& words) {
  if (words.size() < 3 || words.size() % 2 == 0) return kRejected;
  std::vector<std::pair<int*, int>> assignments;
  for (std::size_t i = 1; i + 1 < words.size(); i += 2) {
    const std::string& name = words[i];
    int value = 0;
    if (!ParseByte(words[i + 1], &value)) return kRejected;
    int* target = name == "ACT"   ? &act_
                  : name == "GTO" ? &gto_
                  : name == "POS" ? &pos_request_
                  : name == "SPE" ? &spe_
                  : name == "FOR" ? &for_
                  : name == "ATR" ? &atr_
                  : name == "ARD" ? &ard_
                                  : nullptr;
    if (target == nullptr) return kRejected;
    if ((target == &act_ || target == &gto_) && value > 1) return kRejected;
    assignments.emplace_back(target, value);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  Update();
  const double now = NowS();
  const int act_before = act_;
  bool gto_written = false;
  bool pos_written = false;
  for (auto [target, value] : assignments) {
    *target = value;
    gto_written |= target == &gto_;
    pos_written |= target == &pos_request_;
  }
  fingers_.SetSpeed(config_.finger_speed_m_s * (spe_ + 1) / 256.0, now);
  if (act_ == 0) {
    sta_ = robotiq::kStatusReset;
    flt_ = 0;
    fingers_.Stop(now);
    if (gto_ == 1 && (gto_written || pos_written)) flt_ = robotiq::kFaultActivationPending;
    return "ack";
  }
  if (act_before == 0) {  // rising edge: activation starts, faults clear
    sta_ = robotiq::kStatusActivating;
    flt_ = 0;
    activation_started_s_ = now;
    Update();
  }
  if (gto_written && gto_ == 0) {
    fingers_.Stop(now);
  } else if (gto_ == 1 && (gto_written || pos_written)) {
    if (sta_ != robotiq::kStatusActive) {
      flt_ = robotiq::kFaultActivationPending;
    } else {
      pre_ = pos_request_;
      fingers_.MoveTowards(robotiq::WidthOfPositionByte(pre_, stroke_m_), now);
    }
  }
  return "ack";
}

std::string Robotiq2fSim::Get(const std::string& variable) {
  std::lock_guard<std::mutex> lock(mutex_);
  Update();
  int value = 0;
  if (variable == "ACT") {
    value = act_;
  } else if (variable == "GTO") {
    value = gto_;
  } else if (variable == "POS") {
    value = robotiq::PositionByteOfWidth(fingers_.width_m(), stroke_m_);
  } else if (variable == "PRE") {
    value = pre_;
  } else if (variable == "SPE") {
    value = spe_;
  } else if (variable == "FOR") {
    value = for_;
  } else if (variable == "STA") {
    value = sta_;
  } else if (variable == "FLT") {
    value = flt_;
  } else if (variable == "OBJ") {
    switch (fingers_.contact()) {
      case SimulatedFingers::Contact::kStoppedOpening:
        value = robotiq::kObjectStoppedOpening;
        break;
      case SimulatedFingers::Contact::kStoppedClosing:
        value = robotiq::kObjectStoppedClosing;
        break;
      case SimulatedFingers::Contact::kNone:
        value = fingers_.moving() ? robotiq::kObjectMoving : robotiq::kObjectAtPosition;
        break;
    }
  } else {
    return kRejected;
  }
  return variable + " " + std::to_string(value) + "\n";
}

void Robotiq2fSim::SetObjectWidth(double object_width_m) {
  std::lock_guard<std::mutex> lock(mutex_);
  fingers_.SetObjectWidth(object_width_m, NowS());
}

double Robotiq2fSim::width_m() {
  std::lock_guard<std::mutex> lock(mutex_);
  Update();
  return fingers_.width_m();
}

}  // namespace graspd

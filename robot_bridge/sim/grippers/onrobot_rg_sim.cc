#include "robot_bridge/sim/grippers/onrobot_rg_sim.h"

#include <arpa/inet.h>
#include <modbus/modbus.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "robot_bridge/grippers/gripper_models.h"
#include "robot_bridge/grippers/onrobot_rg_registers.h"

namespace graspd {
namespace {

constexpr int kRegisterCount = 280;
constexpr int kWritableRegisters = 3;  // 0–2
constexpr int kActualWidthWithOffsetRegister = 275;
constexpr std::size_t kMaxClients = 8;

struct WriteRange {
  int first = 0;
  int count = 0;  // 0: the request writes nothing
};

// The registers a request writes, from its PDU (offset = MBAP header length).
WriteRange WrittenRegisters(const std::uint8_t* request, int offset, int length) {
  auto word = [&](int at) { return (request[offset + at] << 8) | request[offset + at + 1]; };
  switch (request[offset]) {
    case MODBUS_FC_WRITE_SINGLE_REGISTER:
      if (length >= offset + 5) return {word(1), 1};
      break;
    case MODBUS_FC_WRITE_MULTIPLE_REGISTERS:
      if (length >= offset + 5) return {word(1), word(3)};
      break;
    case MODBUS_FC_WRITE_AND_READ_REGISTERS:
      if (length >= offset + 9) return {word(5), word(7)};
      break;
    default:
      break;
  }
  return {};
}

}  // namespace

struct OnRobotRgSim::Modbus {
  modbus_t* ctx = nullptr;
  modbus_mapping_t* mapping = nullptr;
  ~Modbus() {
    if (mapping != nullptr) modbus_mapping_free(mapping);
    if (ctx != nullptr) modbus_free(ctx);
  }
};

OnRobotRgSim::OnRobotRgSim(const OnRobotRgSimConfig& config, const GripperRange& range)
    : config_(config),
      range_(range),
      epoch_(std::chrono::steady_clock::now()),
      fingers_(range.max_width_m, config.finger_speed_m_s, range.max_width_m) {}

Result<std::unique_ptr<OnRobotRgSim>> OnRobotRgSim::Start(const OnRobotRgSimConfig& config) {
  Result<GripperRange> range = GripperRangeOf("onrobot_" + config.model);
  if (!range.ok() || (config.model != "rg2" && config.model != "rg6")) {
    return InvalidArgument("model", "must be rg2 or rg6, got '" + config.model + "'");
  }
  if (!(config.finger_speed_m_s > 0.0) || !std::isfinite(config.finger_speed_m_s)) {
    return InvalidArgument("finger_speed_m_s", "must be positive");
  }
  if (!(config.object_width_m >= 0.0) || !std::isfinite(config.object_width_m)) {
    return InvalidArgument("object_width_m", "must be 0 (none) or positive");
  }
  if (config.unit < 0 || config.unit > 255) return InvalidArgument("unit", "must be 0–255");
  in_addr parsed{};
  if (config.host.empty() || inet_pton(AF_INET, config.host.c_str(), &parsed) != 1) {
    return InvalidArgument("host", "must be a numeric IPv4 address, got '" + config.host + "'");
  }

  std::unique_ptr<OnRobotRgSim> sim(new OnRobotRgSim(config, *range));
  sim->fingers_.SetObjectWidth(config.object_width_m, 0.0);
  sim->modbus_ = std::make_unique<Modbus>();
  sim->modbus_->ctx = modbus_new_tcp(config.host.c_str(), config.port);
  sim->modbus_->mapping = modbus_mapping_new(0, 0, kRegisterCount, 0);
  if (sim->modbus_->ctx == nullptr || sim->modbus_->mapping == nullptr) {
    return Error{ErrorCode::kInternal, "", std::string("libmodbus: ") + modbus_strerror(errno)};
  }
  // A request's bytes may arrive in pieces; allow a generous gap between them.
  modbus_set_byte_timeout(sim->modbus_->ctx, 1, 0);
  sim->listen_fd_ = modbus_tcp_listen(sim->modbus_->ctx, 8);
  if (sim->listen_fd_ < 0) {
    return Error{
        ErrorCode::kInternal, "port",
        "listen " + config.host + ":" + std::to_string(config.port) + ": " + std::strerror(errno)};
  }
  sockaddr_in bound{};
  socklen_t length = sizeof(bound);
  ::getsockname(sim->listen_fd_, reinterpret_cast<sockaddr*>(&bound), &length);
  sim->port_ = ntohs(bound.sin_port);
  {
    std::lock_guard<std::mutex> lock(sim->state_mutex_);
    sim->UpdateReadRegisters();
  }
  sim->thread_ = std::thread([s = sim.get()] { s->Serve(); });
  return sim;
}

OnRobotRgSim::~OnRobotRgSim() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(clients_mutex_);
  for (int fd : clients_) ::close(fd);
  clients_.clear();
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

double OnRobotRgSim::NowS() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
}

void OnRobotRgSim::UpdateReadRegisters() {
  fingers_.Advance(NowS());
  std::uint16_t* registers = modbus_->mapping->tab_registers;
  const auto width =
      static_cast<std::uint16_t>(std::lround(fingers_.width_m() / onrobot::kWidthUnitM));
  registers[onrobot::kActualWidthRegister] = width;
  registers[kActualWidthWithOffsetRegister] = width;
  std::uint16_t status = 0;
  if (fingers_.moving()) status |= onrobot::kStatusBusy;
  if (fingers_.contact() != SimulatedFingers::Contact::kNone)
    status |= onrobot::kStatusGripDetected;
  registers[onrobot::kStatusRegister] = status;
}

void OnRobotRgSim::SetObjectWidth(double object_width_m) {
  std::lock_guard<std::mutex> lock(state_mutex_);
  fingers_.SetObjectWidth(object_width_m, NowS());
}

double OnRobotRgSim::width_m() {
  std::lock_guard<std::mutex> lock(state_mutex_);
  fingers_.Advance(NowS());
  return fingers_.width_m();
}

bool OnRobotRgSim::busy() {
  std::lock_guard<std::mutex> lock(state_mutex_);
  fingers_.Advance(NowS());
  return fingers_.moving();
}

void OnRobotRgSim::DropConnections() {
  // Shut down only: the serving thread sees end of stream and closes the
  // descriptor itself, so no descriptor is closed under its feet.
  std::lock_guard<std::mutex> lock(clients_mutex_);
  for (int fd : clients_) ::shutdown(fd, SHUT_RDWR);
}

void OnRobotRgSim::CloseClient(int fd) {
  std::lock_guard<std::mutex> lock(clients_mutex_);
  clients_.erase(std::remove(clients_.begin(), clients_.end(), fd), clients_.end());
  ::close(fd);
}

void OnRobotRgSim::Serve() {
  while (!stop_) {
    std::vector<pollfd> fds{{listen_fd_, POLLIN, 0}};
    {
      std::lock_guard<std::mutex> lock(clients_mutex_);
      for (int fd : clients_) fds.push_back({fd, POLLIN, 0});
    }
    const int ready = ::poll(fds.data(), fds.size(), 50);
    if (ready <= 0) continue;
    for (std::size_t i = 1; i < fds.size(); ++i) {
      if (fds[i].revents == 0) continue;
      if (!HandleRequest(fds[i].fd)) CloseClient(fds[i].fd);
    }
    if ((fds[0].revents & POLLIN) != 0) {
      int listen_fd = listen_fd_;
      const int client = modbus_tcp_accept(modbus_->ctx, &listen_fd);
      if (client < 0) continue;
      std::lock_guard<std::mutex> lock(clients_mutex_);
      if (clients_.size() >= kMaxClients) {
        ::close(client);
      } else {
        clients_.push_back(client);
        ++accepted_;
      }
    }
  }
}

bool OnRobotRgSim::HandleRequest(int fd) {
  modbus_t* ctx = modbus_->ctx;
  modbus_set_socket(ctx, fd);
  std::uint8_t request[MODBUS_TCP_MAX_ADU_LENGTH];
  const int length = modbus_receive(ctx, request);
  if (length <= 0) return false;  // closed, reset, or a frame that stalled mid-way
  ++requests_;
  const int offset = modbus_get_header_length(ctx);  // 7: MBAP incl. unit id
  // libmodbus serves every unit id on TCP; a gateway only serves its devices.
  if (request[offset - 1] != config_.unit) {
    return modbus_reply_exception(ctx, request, MODBUS_EXCEPTION_GATEWAY_TARGET) >= 0;
  }
  const WriteRange written = WrittenRegisters(request, offset, length);
  if (written.count > 0 && written.first + written.count > kWritableRegisters) {
    return modbus_reply_exception(ctx, request, MODBUS_EXCEPTION_ILLEGAL_DATA_ADDRESS) >= 0;
  }
  std::lock_guard<std::mutex> lock(state_mutex_);
  UpdateReadRegisters();
  const int replied = modbus_reply(ctx, request, length, modbus_->mapping);
  const bool control_written = written.count > 0 && written.first <= onrobot::kControlRegister &&
                               written.first + written.count > onrobot::kControlRegister;
  if (control_written) {
    const std::uint16_t* registers = modbus_->mapping->tab_registers;
    const std::uint16_t control = registers[onrobot::kControlRegister];
    if (control == onrobot::kControlGrip || control == onrobot::kControlGripWithOffset) {
      const double width = registers[onrobot::kTargetWidthRegister] * onrobot::kWidthUnitM;
      fingers_.MoveTowards(std::clamp(width, range_.min_width_m, range_.max_width_m), NowS());
    } else if (control == onrobot::kControlStop) {
      fingers_.Stop(NowS());
    }
    UpdateReadRegisters();
  }
  return replied >= 0;
}

}  // namespace graspd

// Bytes as request lines to the simulated Robotiq 2F (graspd-gripper-sim),
// each answered by Robotiq2fSim::Answer as a connection is. Invariants: every
// reply is nothing, "ack", the rejection "?\n", or for "GET VAR" a line
// "VAR n\n" that the real driver's parser (robotiq::ParseGetReply) accepts,
// with n a register byte (0-255).
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>

#include "core/common/check.h"
#include "robot_bridge/grippers/robotiq_2f_protocol.h"
#include "robot_bridge/sim/grippers/robotiq_2f_sim.h"

namespace {

graspd::Robotiq2fSim& Sim() {
  static const std::unique_ptr<graspd::Robotiq2fSim> sim = [] {
    graspd::Robotiq2fSimConfig config;
    config.port = 0;
    config.activation_time_s = 0;
    graspd::Result<std::unique_ptr<graspd::Robotiq2fSim>> started =
        graspd::Robotiq2fSim::Start(config);
    GRASPD_CHECK(started.ok());
    return std::move(*started);
  }();
  return *sim;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  graspd::Robotiq2fSim& sim = Sim();
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  while (!rest.empty()) {
    const std::size_t end = rest.find('\n');
    const std::string line(rest.substr(0, end));
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
    const std::string reply = sim.Answer(line);
    if (reply.empty() || reply == "ack" || reply == "?\n") continue;
    std::istringstream words(line);
    std::string get, variable;
    words >> get >> variable;
    GRASPD_CHECK(get == "GET" && reply.back() == '\n');
    graspd::Result<int> value = graspd::robotiq::ParseGetReply(
        std::string_view(reply).substr(0, reply.size() - 1), variable);
    GRASPD_CHECK(value.ok() && *value >= 0 && *value <= 255);
  }
  return 0;
}

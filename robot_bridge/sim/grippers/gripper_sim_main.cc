// graspd-gripper-sim: one simulated gripper controller on loopback (or any
// interface) for demos and compose files.
//   graspd-gripper-sim --type onrobot_rg6|onrobot_rg2|robotiq_2f85|robotiq_2f140
//                      [--host 127.0.0.1] [--port P] [--object-width-m W]
// --port defaults to the protocol's port (502 / 63352); 0 picks a free one.
// Prints "ready <port>" once it listens; exits 0 on SIGTERM or SIGINT, 2 on a
// bad argument, 1 when it cannot start.

#include <pthread.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

#include "robot_bridge/sim/grippers/onrobot_rg_sim.h"
#include "robot_bridge/sim/grippers/robotiq_2f_sim.h"

namespace {

struct Options {
  std::string type;
  std::string host = "127.0.0.1";
  std::optional<long> port;
  double object_width_m = 0.0;
};

int Usage(const char* why) {
  std::fprintf(stderr,
               "graspd-gripper-sim: %s\nusage: graspd-gripper-sim --type "
               "onrobot_rg6|onrobot_rg2|robotiq_2f85|robotiq_2f140 [--host H] [--port P] "
               "[--object-width-m W]\n",
               why);
  return 2;
}

bool ParseNumber(const char* text, double* value) {
  char* end = nullptr;
  *value = std::strtod(text, &end);
  return end != text && *end == '\0';
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) return Usage(("missing value for " + flag).c_str());
    const char* value = argv[++i];
    double number = 0.0;
    if (flag == "--type") {
      options.type = value;
    } else if (flag == "--host") {
      options.host = value;
    } else if (flag == "--port") {
      if (!ParseNumber(value, &number) || number < 0 || number > 65535 ||
          number != static_cast<long>(number)) {
        return Usage("--port must be an integer 0–65535");
      }
      options.port = static_cast<long>(number);
    } else if (flag == "--object-width-m") {
      if (!ParseNumber(value, &options.object_width_m)) return Usage("--object-width-m: a number");
    } else {
      return Usage(("unknown flag " + flag).c_str());
    }
  }

  // Block the stop signals before any thread starts, so only sigwait sees them.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  std::unique_ptr<graspd::OnRobotRgSim> onrobot;
  std::unique_ptr<graspd::Robotiq2fSim> robotiq;
  std::uint16_t port = 0;
  if (options.type == "onrobot_rg6" || options.type == "onrobot_rg2") {
    graspd::OnRobotRgSimConfig config;
    config.host = options.host;
    config.model = options.type.substr(8);
    config.object_width_m = options.object_width_m;
    if (options.port) config.port = static_cast<std::uint16_t>(*options.port);
    auto started = graspd::OnRobotRgSim::Start(config);
    if (!started.ok()) {
      std::fprintf(stderr, "graspd-gripper-sim: %s\n", started.error().ToString().c_str());
      return 1;
    }
    onrobot = std::move(started).value();
    port = onrobot->port();
  } else if (options.type == "robotiq_2f85" || options.type == "robotiq_2f140") {
    graspd::Robotiq2fSimConfig config;
    config.host = options.host;
    config.model = options.type.substr(8);
    config.object_width_m = options.object_width_m;
    if (options.port) config.port = static_cast<std::uint16_t>(*options.port);
    auto started = graspd::Robotiq2fSim::Start(config);
    if (!started.ok()) {
      std::fprintf(stderr, "graspd-gripper-sim: %s\n", started.error().ToString().c_str());
      return 1;
    }
    robotiq = std::move(started).value();
    port = robotiq->port();
  } else {
    return Usage("--type must be onrobot_rg6, onrobot_rg2, robotiq_2f85 or robotiq_2f140");
  }
  std::printf("ready %u\n", static_cast<unsigned>(port));
  std::fflush(stdout);
  int received = 0;
  sigwait(&stop_signals, &received);
  return 0;
}

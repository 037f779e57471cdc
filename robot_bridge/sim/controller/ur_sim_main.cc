// graspd-ur-sim: the simulated UR controller (RTDE, primary, secondary and
// Dashboard ports over one simulated UR5) for demos, compose files and tests.
//   graspd-ur-sim [--host 127.0.0.1] [--rtde-port 30004] [--primary-port 30001]
//                 [--secondary-port 30002] [--dashboard-port 29999]
//                 [--initial-q q0,q1,q2,q3,q4,q5] [--running]
// Prints one line "ready rtde=<port> primary=<port> secondary=<port>
// dashboard=<port>" when listening; SIGTERM / SIGINT exit cleanly (status 0).

#include <pthread.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "robot_bridge/sim/controller/ur_controller_sim.h"

namespace {

using graspd::ur::UrControllerSimConfig;

int Usage(const std::string& why) {
  std::fprintf(stderr,
               "graspd-ur-sim: %s\nusage: graspd-ur-sim [--host H] [--rtde-port P] "
               "[--primary-port P] [--secondary-port P] [--dashboard-port P] "
               "[--initial-q q0,...,q5] [--running]\n",
               why.c_str());
  return 2;
}

bool ParsePort(const std::string& text, std::uint16_t* port) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < 0 || v > 65535) return false;
  *port = static_cast<std::uint16_t>(v);
  return true;
}

bool ParseJoints(const std::string& text, graspd::JointVector* q) {
  std::istringstream in(text);
  std::string item;
  std::size_t i = 0;
  while (std::getline(in, item, ',')) {
    if (i >= 6) return false;
    char* end = nullptr;
    (*q)[i] = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite((*q)[i])) return false;
    ++i;
  }
  return i == 6;
}

}  // namespace

int main(int argc, char** argv) {
  UrControllerSimConfig config;
  bool running = false;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--running") {
      running = true;
      continue;
    }
    if (i + 1 >= argc) return Usage("missing value for " + flag);
    const std::string value = argv[++i];
    bool ok = true;
    if (flag == "--host") {
      config.host = value;
    } else if (flag == "--rtde-port") {
      ok = ParsePort(value, &config.rtde_port);
    } else if (flag == "--primary-port") {
      ok = ParsePort(value, &config.primary_port);
    } else if (flag == "--secondary-port") {
      ok = ParsePort(value, &config.secondary_port);
    } else if (flag == "--dashboard-port") {
      ok = ParsePort(value, &config.dashboard_port);
    } else if (flag == "--initial-q") {
      ok = ParseJoints(value, &config.arm.initial_q);
    } else {
      return Usage("unknown flag " + flag);
    }
    if (!ok) return Usage("bad value for " + flag + ": '" + value + "'");
  }
  if (running) config.arm.initial_mode = graspd::ur::RobotMode::kRunning;

  // Block the signals in every thread; the main thread waits for them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  auto sim = graspd::ur::UrControllerSim::Start(config);
  if (!sim.ok()) {
    std::fprintf(stderr, "graspd-ur-sim: %s\n", sim.error().ToString().c_str());
    return 1;
  }
  std::printf("ready rtde=%u primary=%u secondary=%u dashboard=%u\n", (*sim)->rtde_port(),
              (*sim)->primary_port(), (*sim)->secondary_port(), (*sim)->dashboard_port());
  std::fflush(stdout);
  int received = 0;
  sigwait(&signals, &received);
  std::fprintf(stderr, "graspd-ur-sim: signal %d, exiting\n", received);
  return 0;
}

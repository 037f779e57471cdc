// graspd-health-probe, the real binary, against a real loopback graspd: exit 0
// only while grpc.health.v1 says SERVING, 1 once shutdown begins, for an
// unknown service, with nothing listening (quickly) and against a peer that
// never answers (within --timeout-ms); --tcp checks a plain port.
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "tests/server/test_server.h"

namespace graspd::server::testing {
namespace {

using Clock = std::chrono::steady_clock;

struct ProbeRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
  std::chrono::milliseconds elapsed{0};
};

ProbeRun RunProbe(const std::string& args) {
  const std::string command = std::string(GRASPD_HEALTH_PROBE_BINARY) + " " + args + " 2>&1";
  ProbeRun run;
  const Clock::time_point start = Clock::now();
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) run.output += buffer;
  const int status = pclose(pipe);
  run.elapsed = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start);
  if (WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  return run;
}

// A loopback TCP socket bound to a free port; listening or not.
class LoopbackSocket {
 public:
  explicit LoopbackSocket(bool listen) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof addr;
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0 &&
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &length) == 0) {
      port_ = ntohs(addr.sin_port);
    }
    if (listen) ::listen(fd_, 16);
  }
  ~LoopbackSocket() { ::close(fd_); }
  LoopbackSocket(const LoopbackSocket&) = delete;
  LoopbackSocket& operator=(const LoopbackSocket&) = delete;
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

 private:
  int fd_;
  int port_ = 0;
};

TEST(HealthProbeTest, ServingServerExitsZero) {
  TestServer server;
  const ProbeRun whole = RunProbe("--address " + server.address());
  EXPECT_EQ(whole.exit_code, 0) << whole.output;
  EXPECT_EQ(whole.output, "SERVING\n");
  const ProbeRun planning =
      RunProbe("--address " + server.address() + " --service graspd.v1.GraspPlanningService");
  EXPECT_EQ(planning.exit_code, 0) << planning.output;
}

TEST(HealthProbeTest, UnknownServiceExitsOne) {
  TestServer server;
  const ProbeRun run = RunProbe("--address " + server.address() + " --service no.such.Service");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("NOT_FOUND"), std::string::npos) << run.output;
}

TEST(HealthProbeTest, ShuttingDownServerExitsOne) {
  TestServer server;
  ASSERT_EQ(RunProbe("--address " + server.address()).exit_code, 0);
  server.server().BeginShutdown();
  const ProbeRun run = RunProbe("--address " + server.address());
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_EQ(run.output, "NOT_SERVING\n");
}

TEST(HealthProbeTest, NothingListeningExitsOneQuickly) {
  const LoopbackSocket closed(/*listen=*/false);  // bound, so no one else takes the port
  const ProbeRun run = RunProbe("--address " + closed.address() + " --timeout-ms 3000");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("UNAVAILABLE"), std::string::npos) << run.output;
  EXPECT_LT(run.elapsed.count(), 3000) << "a refused connection must not wait for the deadline";
}

TEST(HealthProbeTest, SilentPeerExitsOneWithinTimeout) {
  // The kernel accepts the TCP connection into the backlog, but nothing ever
  // speaks HTTP/2: only the deadline ends the check. The bound sits well below
  // the probe's default deadline (2000 ms), so a probe that ignored
  // --timeout-ms would fail it; the time a loaded machine adds to starting a
  // process is taken out by keeping the fastest of up to three runs.
  constexpr int kTimeoutMs = 400, kBoundMs = 1500;
  const LoopbackSocket silent(/*listen=*/true);
  const std::string args =
      "--address " + silent.address() + " --timeout-ms " + std::to_string(kTimeoutMs);
  ProbeRun fastest;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const ProbeRun run = RunProbe(args);
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_NE(run.output.find("DEADLINE_EXCEEDED"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(std::string("(").append(silent.address()).append(")")),
              std::string::npos)
        << run.output;
    EXPECT_GE(run.elapsed.count(), kTimeoutMs - 50)
        << "answered before its deadline: " << run.output;
    if (attempt == 0 || run.elapsed < fastest.elapsed) fastest = run;
    if (fastest.elapsed.count() < kBoundMs) break;
  }
  EXPECT_LT(fastest.elapsed.count(), kBoundMs)
      << "the probe did not keep --timeout-ms " << kTimeoutMs << ": " << fastest.output;
}

TEST(HealthProbeTest, TcpModeChecksThePortOnly) {
  const LoopbackSocket listening(/*listen=*/true);
  const ProbeRun open = RunProbe("--tcp " + listening.address() + " --timeout-ms 1000");
  EXPECT_EQ(open.exit_code, 0) << open.output;
  EXPECT_EQ(open.output, "OPEN\n");
  const LoopbackSocket closed(/*listen=*/false);
  const ProbeRun refused = RunProbe("--tcp " + closed.address() + " --timeout-ms 1000");
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_NE(refused.output.find("CLOSED"), std::string::npos) << refused.output;
  EXPECT_EQ(RunProbe("--tcp no-port-here").exit_code, 1);
}

TEST(HealthProbeTest, BadArgumentsExitOneAndHelpZero) {
  EXPECT_EQ(RunProbe("--no-such-flag").exit_code, 1);
  EXPECT_EQ(RunProbe("--timeout-ms 0").exit_code, 1);
  EXPECT_EQ(RunProbe("--tls-ca /x.pem").exit_code, 1) << "--tls-ca needs --tls";
  EXPECT_EQ(RunProbe("--help").exit_code, 0);
}

}  // namespace
}  // namespace graspd::server::testing

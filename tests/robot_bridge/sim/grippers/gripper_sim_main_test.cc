// graspd-gripper-sim as a process: announces its port, serves, stops on SIGTERM.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "robot_bridge/net/tcp_socket.h"

namespace {

using std::chrono::milliseconds;

struct Child {
  pid_t pid = -1;
  FILE* out = nullptr;
};

Child Spawn(const std::vector<std::string>& args) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(pipe_fds[1], STDOUT_FILENO);
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    std::vector<char*> argv;
    std::string path = GRASPD_GRIPPER_SIM_PATH;
    argv.push_back(path.data());
    std::vector<std::string> copies = args;
    for (std::string& arg : copies) argv.push_back(arg.data());
    argv.push_back(nullptr);
    ::execv(path.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(pipe_fds[1]);
  return Child{pid, ::fdopen(pipe_fds[0], "r")};
}

int WaitExit(pid_t pid) {
  int status = 0;
  for (int i = 0; i < 500; ++i) {  // up to 5 s, never forever
    if (::waitpid(pid, &status, WNOHANG) == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    ::usleep(10000);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -2;
}

// Hex of the bytes, for failure messages (the Modbus reply is binary).
std::string Hex(const std::string& bytes) {
  std::string out;
  char byte[4];
  for (const char c : bytes) {
    std::snprintf(byte, sizeof byte, "%02x ", static_cast<unsigned char>(c));
    out.append(byte);
  }
  return out;
}

// Starts the simulator, sends `request` and requires exactly `expected_reply`
// back, then stops it with SIGTERM.
void ExpectServesAndStops(const std::string& type, const std::string& request,
                          const std::string& expected_reply) {
  Child child = Spawn({"--type", type, "--port", "0", "--object-width-m", "0.05"});
  ASSERT_GT(child.pid, 0);
  ASSERT_NE(child.out, nullptr);
  unsigned port = 0;
  ASSERT_EQ(std::fscanf(child.out, "ready %u", &port), 1);
  auto stream = graspd::net::TcpStream::Connect("127.0.0.1", static_cast<std::uint16_t>(port),
                                                milliseconds(1000));
  ASSERT_TRUE(stream.ok());
  ASSERT_FALSE(stream->WriteAll(request));
  std::string reply(expected_reply.size(), '\0');
  EXPECT_FALSE(stream->ReadExact(reinterpret_cast<std::uint8_t*>(reply.data()), reply.size(),
                                 milliseconds(2000)));
  EXPECT_EQ(Hex(reply), Hex(expected_reply));
  ::kill(child.pid, SIGTERM);
  EXPECT_EQ(WaitExit(child.pid), 0);
  std::fclose(child.out);
}

TEST(GripperSimMainTest, RobotiqAnnouncesItsPortServesAndExitsOnSigterm) {
  // Not activated yet: activation status 0 (robot_bridge/grippers/robotiq_2f_protocol.h).
  ExpectServesAndStops("robotiq_2f85", "GET STA\n", "STA 0\n");
}

TEST(GripperSimMainTest, OnRobotAnnouncesItsPortServesAndExitsOnSigterm) {
  // Read holding register 267 (actual width, 0.1 mm), unit 65
  // (robot_bridge/grippers/onrobot_rg_registers.h).
  const std::string request("\x00\x01\x00\x00\x00\x06\x41\x03\x01\x0b\x00\x01", 12);
  // MBAP header: transaction 1 echoed, protocol 0, 5 bytes follow, unit 65; then
  // function 0x03, 2 data bytes, the width: an RG6 starts fully open, 160 mm =
  // 1600 = 0x0640 (the 50 mm object is between the fingers, not yet gripped).
  const std::string reply("\x00\x01\x00\x00\x00\x05\x41\x03\x02\x06\x40", 11);
  ExpectServesAndStops("onrobot_rg6", request, reply);
}

TEST(GripperSimMainTest, BadArgumentsExitWithUsage) {
  Child child = Spawn({"--type", "gripper_x"});
  ASSERT_GT(child.pid, 0);
  EXPECT_EQ(WaitExit(child.pid), 2);
  std::fclose(child.out);
}

}  // namespace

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

void ExpectServesAndStops(const std::string& type, const std::string& request,
                          std::size_t reply_bytes) {
  Child child = Spawn({"--type", type, "--port", "0", "--object-width-m", "0.05"});
  ASSERT_GT(child.pid, 0);
  ASSERT_NE(child.out, nullptr);
  unsigned port = 0;
  ASSERT_EQ(std::fscanf(child.out, "ready %u", &port), 1);
  auto stream = graspd::net::TcpStream::Connect("127.0.0.1", static_cast<std::uint16_t>(port),
                                                milliseconds(1000));
  ASSERT_TRUE(stream.ok());
  ASSERT_FALSE(stream->WriteAll(request));
  std::vector<std::uint8_t> reply(reply_bytes);
  EXPECT_FALSE(stream->ReadExact(reply.data(), reply.size(), milliseconds(2000)));
  ::kill(child.pid, SIGTERM);
  EXPECT_EQ(WaitExit(child.pid), 0);
  std::fclose(child.out);
}

TEST(GripperSimMainTest, RobotiqAnnouncesItsPortServesAndExitsOnSigterm) {
  ExpectServesAndStops("robotiq_2f85", "GET STA\n", 6);  // "STA 0\n"
}

TEST(GripperSimMainTest, OnRobotAnnouncesItsPortServesAndExitsOnSigterm) {
  // Read holding register 267, unit 65: 7-byte header + 0x03, count, one word.
  const std::string request("\x00\x01\x00\x00\x00\x06\x41\x03\x01\x0b\x00\x01", 12);
  ExpectServesAndStops("onrobot_rg6", request, 11);
}

TEST(GripperSimMainTest, BadArgumentsExitWithUsage) {
  Child child = Spawn({"--type", "gripper_x"});
  ASSERT_GT(child.pid, 0);
  EXPECT_EQ(WaitExit(child.pid), 2);
  std::fclose(child.out);
}

}  // namespace

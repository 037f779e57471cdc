// The graspd executable: serves on a port it picks, turns SIGTERM into a clean
// exit 0 after draining, and logs JSON lines when asked to.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/test_server.h"

extern char** environ;

namespace graspd::server::testing {
namespace {

TEST(GraspdBinaryTest, ServesThenExitsZeroOnSigterm) {
  const std::string log_path =
      (std::filesystem::temp_directory_path() / "graspd_binary_test.log").string();
  int out_pipe[2];
  ASSERT_EQ(pipe(out_pipe), 0);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, out_pipe[0]);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const char* argv[] = {GRASPD_BINARY, "--listen-address",
                        "127.0.0.1:0", "--worker-threads",
                        "1",           "--log-format",
                        "json",        "--drain-timeout-ms",
                        "500",         nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, GRASPD_BINARY, &actions, nullptr, const_cast<char**>(argv), environ),
            0);
  posix_spawn_file_actions_destroy(&actions);
  close(out_pipe[1]);

  FILE* out = fdopen(out_pipe[0], "r");
  char line[256] = {};
  ASSERT_NE(fgets(line, sizeof line, out), nullptr) << "graspd printed nothing";
  int port = 0;
  ASSERT_EQ(std::sscanf(line, "graspd listening on port %d", &port), 1) << line;
  auto channel =
      grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials());
  EXPECT_EQ(CheckHealth(channel, "graspd.v1.GraspPlanningService"), 1);

  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  fclose(out);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);

  std::ifstream log(log_path);
  std::string entry;
  std::vector<std::string> events;
  while (std::getline(log, entry)) {
    nlohmann::json j = nlohmann::json::parse(entry, nullptr, /*allow_exceptions=*/false);
    ASSERT_FALSE(j.is_discarded()) << "not a JSON line: " << entry;
    events.push_back(j.value("event", ""));
  }
  const std::vector<std::string> expected = {"started", "signal", "shutting_down", "stopped"};
  EXPECT_EQ(events, expected);
}

TEST(GraspdBinaryTest, HelpExitsZeroAndUnknownFlagFails) {
  EXPECT_EQ(std::system(GRASPD_BINARY " --help > /dev/null"), 0);
  EXPECT_NE(std::system(GRASPD_BINARY " --no-such-flag 2> /dev/null"), 0);
}

}  // namespace
}  // namespace graspd::server::testing

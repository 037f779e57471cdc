// The graspd executable: serves on a port it picks, turns SIGTERM into a clean
// exit 0 after draining, and logs JSON lines when asked to.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/graspd_process.h"
#include "tests/server/test_server.h"

namespace graspd::server::testing {
namespace {

using graspd::testing::GraspdProcess;

TEST(GraspdBinaryTest, ServesThenExitsZeroOnSigterm) {
  const std::string log_path =
      (std::filesystem::temp_directory_path() / "graspd_binary_test.log").string();
  GraspdProcess graspd(GRASPD_BINARY,
                       {"--listen-address", "127.0.0.1:0", "--worker-threads", "1", "--log-format",
                        "json", "--drain-timeout-ms", "500"},
                       log_path);
  const std::optional<std::string> line = graspd.ReadLine();
  ASSERT_TRUE(line) << "graspd printed nothing";
  int port = 0;
  ASSERT_EQ(std::sscanf(line->c_str(), "graspd listening on port %d", &port), 1) << *line;
  auto channel =
      grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials());
  EXPECT_EQ(CheckHealth(channel, "graspd.v1.GraspPlanningService"), 1);

  const int status = graspd.Terminate();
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

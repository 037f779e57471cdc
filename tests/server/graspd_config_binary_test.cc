// The graspd executable and its config: a bad value in any section stops it
// before it listens (exit 2, the key on stderr); a deprecated key still works
// and is logged once as a warning.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/graspd_process.h"
#include "tests/support/test_data.h"

namespace graspd::server {
namespace {

using graspd::testing::GraspdProcess;

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

// Runs graspd with `args` to completion; returns its exit status, stderr in `err`.
int RunGraspd(const std::vector<std::string>& args, std::string& err) {
  const std::string err_path = TempPath("graspd_config_binary_test.err");
  std::string command = GRASPD_BINARY;
  for (const std::string& a : args) command.append(" '").append(a).append("'");
  command.append(" > /dev/null 2> ").append(err_path);
  const int status = std::system(command.c_str());
  err = graspd::testing::ReadFileBytes(err_path);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(GraspdConfigBinaryTest, BadSegmentationValueStopsStartUpNamingTheKey) {
  std::string err;
  EXPECT_EQ(
      RunGraspd({"--listen-address", "127.0.0.1:0", "--segmentation-plane-distance-m=-1"}, err), 2);
  EXPECT_NE(err.find("segmentation.plane_distance_m: "), std::string::npos) << err;

  const std::string config = TempPath("graspd_config_binary_test.yaml");
  std::ofstream(config) << "listen_address: 127.0.0.1:0\nsegmentation:\n  voxel_size_m: -0.5\n";
  EXPECT_EQ(RunGraspd({"--config", config}, err), 2);
  EXPECT_NE(err.find("segmentation.voxel_size_m: "), std::string::npos) << err;
}

TEST(GraspdConfigBinaryTest, DeprecatedKeysStartWithOneWarningEach) {
  const std::string config = TempPath("graspd_config_binary_deprecated.yaml");
  std::ofstream(config) << "listen_address: 127.0.0.1:0\nworker_threads: 1\n"
                           "log:\n  format: json\nlimits:\n  max_grasps: 8\n";
  const std::string log_path = TempPath("graspd_config_binary_deprecated.log");
  GraspdProcess graspd(
      GRASPD_BINARY, {"--config", config, "--limits-max-objects", "9", "--drain-timeout-ms", "100"},
      log_path);
  const bool started = graspd.ReadLine().has_value();
  const int status = graspd.Terminate();
  ASSERT_TRUE(started) << graspd::testing::ReadFileBytes(log_path);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);

  std::map<std::string, std::string> warned;  // old -> new
  int warnings = 0;
  std::ifstream log(log_path);
  for (std::string entry; std::getline(log, entry);) {
    nlohmann::json j = nlohmann::json::parse(entry, nullptr, /*allow_exceptions=*/false);
    ASSERT_FALSE(j.is_discarded()) << "not a JSON line: " << entry;
    if (j.value("event", "") != "deprecated_config_key") continue;
    ++warnings;
    warned[j.value("old", "")] = j.value("new", "");
  }
  const std::map<std::string, std::string> expected = {
      {"log.format", "log_format"},
      {"limits.max_grasps", "default_max_grasps"},
      {"--limits-max-objects", "--default-max-objects"},
  };
  EXPECT_EQ(warned, expected);
  EXPECT_EQ(warnings, 3);
}

}  // namespace
}  // namespace graspd::server

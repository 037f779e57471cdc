// ServerConfig: YAML loading, flags over YAML, --help, validation.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "server/config/config_fields.h"
#include "server/config/config_loader.h"
#include "tests/support/test_data.h"

namespace graspd::server {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

CommandLineOutcome Parse(const std::vector<std::string>& args) {
  std::vector<const char*> argv = {"graspd"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  return ParseServerCommandLine(static_cast<int>(argv.size()), argv.data());
}

TEST(ServerConfigTest, DefaultsAreDocumentedValuesAndValid) {
  ServerConfig c;
  // Loopback: robot control is never offered to the network by default.
  EXPECT_EQ(c.listen_address, "127.0.0.1:50051");
  EXPECT_TRUE(c.robot.enabled);
  EXPECT_FALSE(c.insecure_robot_control);
  EXPECT_EQ(c.queue_capacity, 16);
  EXPECT_EQ(c.max_message_bytes, 64 << 20);
  EXPECT_EQ(c.upload_chunk_max_bytes, 1 << 20);
  EXPECT_EQ(c.drain_timeout_ms, 5000);
  EXPECT_GE(EffectiveWorkerThreads(c), 1);
  EXPECT_FALSE(ValidateServerConfig(c).has_value());
}

// The example documents the defaults: it must not drift from the struct.
TEST(ServerConfigTest, ExampleFileParsesToTheDefaults) {
  Result<ServerConfig> c =
      LoadServerConfigFile(graspd::testing::SourcePath("server/graspd.example.yaml"));
  ASSERT_TRUE(c.ok()) << c.error().ToString();
  ServerConfig loaded = *c;
  ServerConfig defaults;
  for (const ConfigField& f : ConfigFields()) {
    std::visit(
        [&](auto* from_file) {
          using Pointer = decltype(from_file);
          EXPECT_EQ(*from_file, *std::get<Pointer>(f.ref(defaults))) << f.key;
        },
        f.ref(loaded));
  }
}

TEST(ServerConfigTest, ExampleFileMentionsEveryKey) {
  const std::string text =
      graspd::testing::ReadFileBytes(graspd::testing::SourcePath("server/graspd.example.yaml"));
  ASSERT_FALSE(text.empty());
  for (const ConfigField& f : ConfigFields()) {
    std::string key = f.key;
    std::string leaf = key.substr(key.rfind('.') == std::string::npos ? 0 : key.rfind('.') + 1);
    EXPECT_NE(text.find(leaf + ":"), std::string::npos) << key;
  }
}

TEST(ServerConfigTest, YamlOverridesNestedKeys) {
  Result<ServerConfig> c = ParseServerConfigYaml(
      "queue_capacity: 3\nlog:\n  format: json\n  level: debug\nplanner:\n  voxel_size_m: 0.01\n"
      "scene_store: {max_scenes: 2}\nkeepalive: {permit_without_calls: false}\n");
  ASSERT_TRUE(c.ok()) << c.error().ToString();
  EXPECT_EQ(c->queue_capacity, 3);
  EXPECT_EQ(c->log_format, LogFormat::kJson);
  EXPECT_EQ(c->log_level, "debug");
  EXPECT_DOUBLE_EQ(c->planner.voxel_size_m, 0.01);
  EXPECT_EQ(c->scene_store.max_scenes, 2);
  EXPECT_FALSE(c->keepalive_permit_without_calls);
  EXPECT_EQ(c->worker_threads, 0);  // untouched keys keep their defaults
}

TEST(ServerConfigTest, UnknownKeyIsAnErrorNamingTheKey) {
  Result<ServerConfig> c = ParseServerConfigYaml("planner:\n  voxel_sise_m: 0.01\n");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(c.error().ToString().find("unknown key 'planner.voxel_sise_m'"), std::string::npos)
      << c.error().ToString();
  Result<ServerConfig> top = ParseServerConfigYaml("queue_capacty: 1\n");
  ASSERT_FALSE(top.ok());
  EXPECT_NE(top.error().ToString().find("'queue_capacty'"), std::string::npos);
}

// Regression (fuzz/server_config_fuzzer): a YAML complex key threw out of the parser.
TEST(ServerConfigTest, ComplexKeyIsAnErrorNotACrash) {
  for (const char* text : {"? [a, b]\n: 1\n", "limits:\n  ? {x: 1}\n  : 2\n"}) {
    Result<ServerConfig> c = ParseServerConfigYaml(text);
    ASSERT_FALSE(c.ok()) << text;
    EXPECT_EQ(c.error().code, ErrorCode::kInvalidArgument);
    EXPECT_NE(c.error().message.find("plain name"), std::string::npos) << c.error().ToString();
  }
}

TEST(ServerConfigTest, WrongTypesNameTheKey) {
  Result<ServerConfig> c = ParseServerConfigYaml("queue_capacity: lots\n");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().field, "queue_capacity");
  Result<ServerConfig> f = ParseServerConfigYaml("log: {format: xml}\n");
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.error().field, "log.format");
  Result<ServerConfig> u = ParseServerConfigYaml("planner: {seed: -1}\n");
  ASSERT_FALSE(u.ok());
  EXPECT_EQ(u.error().field, "planner.seed");
  Result<ServerConfig> m = ParseServerConfigYaml("planner: 3\n");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().field, "planner");
  EXPECT_FALSE(ParseServerConfigYaml("[1, 2]").ok());
  EXPECT_FALSE(ParseServerConfigYaml("a: [").ok());
}

TEST(ServerConfigTest, FlagsOverrideTheYamlFile) {
  const std::string path =
      WriteTemp("graspd_config_test.yaml", "queue_capacity: 3\nworker_threads: 2\n");
  CommandLineOutcome out = Parse({"--config", path, "--queue-capacity", "7",
                                  "--planner-voxel-size-m", "0.004", "--log-format", "json"});
  ASSERT_TRUE(out.config.has_value()) << out.message;
  EXPECT_EQ(out.config->queue_capacity, 7);  // flag wins
  EXPECT_EQ(out.config->worker_threads, 2);  // from the file
  EXPECT_DOUBLE_EQ(out.config->planner.voxel_size_m, 0.004);
  EXPECT_EQ(out.config->log_format, LogFormat::kJson);
}

TEST(ServerConfigTest, BadConfigFileOrFlagIsAnErrorExit) {
  const std::string path = WriteTemp("graspd_config_bad.yaml", "no_such_key: 1\n");
  CommandLineOutcome bad_file = Parse({"--config", path});
  EXPECT_FALSE(bad_file.config.has_value());
  EXPECT_NE(bad_file.exit_code, 0);
  EXPECT_NE(bad_file.message.find("no_such_key"), std::string::npos) << bad_file.message;

  CommandLineOutcome bad_flag = Parse({"--no-such-flag", "1"});
  EXPECT_FALSE(bad_flag.config.has_value());
  EXPECT_NE(bad_flag.exit_code, 0);

  CommandLineOutcome invalid = Parse({"--queue-capacity", "0"});
  EXPECT_FALSE(invalid.config.has_value());
  EXPECT_NE(invalid.message.find("queue_capacity"), std::string::npos) << invalid.message;
}

TEST(ServerConfigTest, HelpDocumentsEveryKeyWithItsDefault) {
  CommandLineOutcome out = Parse({"--help"});
  EXPECT_FALSE(out.config.has_value());
  EXPECT_EQ(out.exit_code, 0);
  for (const ConfigField& f : ConfigFields()) {
    EXPECT_NE(out.message.find(FlagNameForKey(f.key)), std::string::npos) << f.key;
    EXPECT_NE(out.message.find(std::string("[yaml: ") + f.key + "]"), std::string::npos) << f.key;
  }
  EXPECT_NE(out.message.find("--config"), std::string::npos);
  EXPECT_NE(out.message.find("127.0.0.1:50051"), std::string::npos);
}

TEST(ServerConfigTest, ValidationNamesTheKey) {
  ServerConfig c;
  c.scene_store.max_scene_bytes = 0;
  ASSERT_TRUE(ValidateServerConfig(c).has_value());
  EXPECT_EQ(ValidateServerConfig(c)->field, "scene_store.max_scene_bytes");
  c = {};
  c.listen_address = "127.0.0.1:99999";
  EXPECT_EQ(ValidateServerConfig(c)->field, "listen_address");
  c.listen_address = "localhost";
  EXPECT_EQ(ValidateServerConfig(c)->field, "listen_address");
  c.listen_address = "[::]:0";
  EXPECT_FALSE(ValidateServerConfig(c).has_value());
  c = {};
  c.log_level = "loud";
  EXPECT_EQ(ValidateServerConfig(c)->field, "log_level");
  c = {};
  c.default_gripper.max_opening_m = -1;
  EXPECT_EQ(ValidateServerConfig(c)->field, "default_gripper.max_opening_m");
  c = {};
  c.planner.cluster_tolerance_m = -1;
  ASSERT_TRUE(ValidateServerConfig(c).has_value());
  EXPECT_EQ(ValidateServerConfig(c)->field.rfind("planner.", 0), 0u);
}

}  // namespace
}  // namespace graspd::server

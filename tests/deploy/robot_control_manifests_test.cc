// deploy/k8s/robot-control/*.yaml parse and keep robot control in one process:
// one replica that never overlaps another (Recreate), RobotService on with
// TLS and tokens (the args through graspd's own parser), a Service and a
// NetworkPolicy that select exactly that pod and not the planning replicas.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "server/config/config_loader.h"
#include "server/config/server_config.h"
#include "server/security/listen_exposure.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

namespace fs = std::filesystem;

std::map<std::string, YAML::Node> LoadDir(const fs::path& dir) {
  std::map<std::string, YAML::Node> objects;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    for (const YAML::Node& doc : YAML::LoadAllFromFile(entry.path().string())) {
      const std::string kind = doc["kind"].as<std::string>();
      EXPECT_FALSE(objects.contains(kind)) << "one " << kind << " expected in " << dir;
      if (kind != "Namespace") {
        EXPECT_EQ(doc["metadata"]["namespace"].as<std::string>(), "graspd") << entry.path();
      }
      objects[kind] = doc;
    }
  }
  return objects;
}

std::map<std::string, std::string> Labels(const YAML::Node& node) {
  std::map<std::string, std::string> labels;
  for (const auto& kv : node) labels[kv.first.as<std::string>()] = kv.second.as<std::string>();
  return labels;
}

TEST(RobotControlManifestsTest, OneReplicaWithRobotControlOnBehindItsOwnService) {
  const fs::path dir = graspd::testing::SourceDir() / "deploy" / "k8s" / "robot-control";
  std::map<std::string, YAML::Node> objects = LoadDir(dir);
  for (const char* kind : {"ConfigMap", "Deployment", "Service", "NetworkPolicy"}) {
    ASSERT_TRUE(objects.contains(kind)) << "missing " << kind;
  }
  const YAML::Node deployment = objects["Deployment"];
  EXPECT_EQ(deployment["spec"]["replicas"].as<int>(), 1);
  EXPECT_EQ(deployment["spec"]["strategy"]["type"].as<std::string>(), "Recreate");

  // Its pod: selected by its Service and NetworkPolicy, not by the planning ones.
  const auto pod_labels = Labels(deployment["spec"]["template"]["metadata"]["labels"]);
  const auto selects_pod = [&](const YAML::Node& selector) {
    for (const auto& [key, value] : Labels(selector)) {
      auto it = pod_labels.find(key);
      if (it == pod_labels.end() || it->second != value) return false;
    }
    return true;
  };
  EXPECT_TRUE(selects_pod(objects["Service"]["spec"]["selector"]));
  EXPECT_TRUE(selects_pod(objects["NetworkPolicy"]["spec"]["podSelector"]["matchLabels"]));
  std::map<std::string, YAML::Node> planning = LoadDir(dir.parent_path());
  EXPECT_FALSE(selects_pod(planning["Service"]["spec"]["selector"]));
  EXPECT_NE(planning["HorizontalPodAutoscaler"]["spec"]["scaleTargetRef"]["name"].as<std::string>(),
            deployment["metadata"]["name"].as<std::string>())
      << "no HPA may scale robot control";

  // The args through graspd's parser, with the ConfigMap as --config.
  const YAML::Node container = deployment["spec"]["template"]["spec"]["containers"][0];
  std::vector<std::string> args;
  for (const YAML::Node& a : container["args"]) args.push_back(a.as<std::string>());
  const fs::path temp = fs::path(::testing::TempDir()) / "k8s_graspd_robot.yaml";
  std::ofstream(temp) << objects["ConfigMap"]["data"]["graspd.yaml"].as<std::string>();
  for (std::size_t i = 1; i + 1 < args.size(); ++i) {
    if (args[i] == "--config") args[i + 1] = temp.string();
  }
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  server::CommandLineOutcome outcome =
      server::ParseServerCommandLine(static_cast<int>(argv.size()), argv.data());
  ASSERT_TRUE(outcome.config.has_value()) << outcome.message;
  EXPECT_TRUE(outcome.config->robot.enabled);
  EXPECT_FALSE(outcome.config->insecure_robot_control);
  EXPECT_EQ(server::CheckListenExposure(*outcome.config), std::nullopt);
}

}  // namespace
}  // namespace graspd

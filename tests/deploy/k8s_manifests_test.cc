// deploy/k8s/*.yaml parse and agree with the code: ports with the server's
// defaults and the ConfigMap, probes on the gRPC port, the Deployment's args
// through graspd's own parser and the Job's through graspctl's, the headless
// Service's selector, the HPA's target and the grace period vs the drain.
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "client/graspctl/args.h"
#include "client/graspctl/batch_shard.h"
#include "server/config/config_loader.h"
#include "server/config/server_config.h"
#include "server/security/listen_exposure.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

namespace fs = std::filesystem;

const fs::path kK8sDir = graspd::testing::SourceDir() / "deploy" / "k8s";

int PortOf(const std::string& host_port) {
  const std::size_t colon = host_port.rfind(':');
  return colon == std::string::npos ? -1 : std::atoi(host_port.c_str() + colon + 1);
}

std::vector<std::string> Strings(const YAML::Node& list) {
  std::vector<std::string> out;
  for (const YAML::Node& n : list) out.push_back(n.as<std::string>());
  return out;
}

// The container port named `name`, or -1.
int NamedPort(const YAML::Node& container, const std::string& name) {
  for (const YAML::Node& p : container["ports"]) {
    if (p["name"].as<std::string>() == name) return p["containerPort"].as<int>();
  }
  return -1;
}

// The mountPath of the volume whose source has `key` (configMap,
// persistentVolumeClaim) named `source_name`.
std::string MountOf(const YAML::Node& pod_spec, const YAML::Node& container, const std::string& key,
                    const std::string& source_name) {
  for (const YAML::Node& v : pod_spec["volumes"]) {
    const YAML::Node src = v[key];
    const std::string src_name =
        key == "configMap" ? "name" : (key == "persistentVolumeClaim" ? "claimName" : "");
    if (!src || src[src_name].as<std::string>() != source_name) continue;
    for (const YAML::Node& m : container["volumeMounts"]) {
      if (m["name"].as<std::string>() == v["name"].as<std::string>()) {
        return m["mountPath"].as<std::string>();
      }
    }
  }
  return "";
}

// The mountPath of the Secret volume `secret_name` in `container`, or "".
std::string SecretMountOf(const YAML::Node& pod_spec, const YAML::Node& container,
                          const std::string& secret_name) {
  for (const YAML::Node& v : pod_spec["volumes"]) {
    if (!v["secret"] || v["secret"]["secretName"].as<std::string>() != secret_name) continue;
    for (const YAML::Node& m : container["volumeMounts"]) {
      if (m["name"].as<std::string>() == v["name"].as<std::string>()) {
        return m["mountPath"].as<std::string>();
      }
    }
  }
  return "";
}

class K8sManifestsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const auto& entry : fs::directory_iterator(kK8sDir)) {
      if (entry.path().extension() != ".yaml") continue;
      for (const YAML::Node& doc : YAML::LoadAllFromFile(entry.path().string())) {
        ASSERT_TRUE(doc["apiVersion"] && doc["kind"] && doc["metadata"]["name"]) << entry.path();
        const std::string kind = doc["kind"].as<std::string>();
        if (kind != "Namespace") {
          EXPECT_EQ(doc["metadata"]["namespace"].as<std::string>(), "graspd") << entry.path();
        }
        EXPECT_FALSE(objects_.contains(kind)) << "one " << kind << " expected";
        objects_[kind] = doc;
      }
    }
    for (const char* kind : {"Namespace", "ConfigMap", "Deployment", "Service",
                             "HorizontalPodAutoscaler", "Job", "NetworkPolicy"}) {
      ASSERT_TRUE(objects_.contains(kind)) << "missing " << kind;
    }
  }

  const YAML::Node& Get(const std::string& kind) { return objects_.at(kind); }
  YAML::Node DeploymentContainer() {
    return Get("Deployment")["spec"]["template"]["spec"]["containers"][0];
  }
  std::string SecretMount(const std::string& secret_name) {
    return SecretMountOf(Get("Deployment")["spec"]["template"]["spec"], DeploymentContainer(),
                         secret_name);
  }

  // The Deployment's args through ParseServerCommandLine, with --config
  // pointing at the ConfigMap's graspd.yaml written to a temp file.
  server::ServerConfig EffectiveServerConfig() {
    const YAML::Node pod = Get("Deployment")["spec"]["template"]["spec"];
    const YAML::Node container = DeploymentContainer();
    std::vector<std::string> args = Strings(container["args"]);
    EXPECT_EQ(args.at(0), "/opt/graspd/bin/graspd");
    const std::string config_name = Get("ConfigMap")["metadata"]["name"].as<std::string>();
    const std::string mount = MountOf(pod, container, "configMap", config_name);
    EXPECT_FALSE(mount.empty()) << "the ConfigMap is not mounted";
    const fs::path temp = fs::path(::testing::TempDir()) / "k8s_graspd.yaml";
    std::ofstream(temp) << Get("ConfigMap")["data"]["graspd.yaml"].as<std::string>();
    bool replaced = false;
    for (std::size_t i = 1; i + 1 < args.size(); ++i) {
      if (args[i] == "--config") {
        EXPECT_EQ(args[i + 1], mount + "/graspd.yaml");
        args[i + 1] = temp.string();
        replaced = true;
      }
    }
    EXPECT_TRUE(replaced) << "the Deployment does not pass --config";
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    server::CommandLineOutcome outcome =
        server::ParseServerCommandLine(static_cast<int>(argv.size()), argv.data());
    EXPECT_TRUE(outcome.config.has_value()) << outcome.message;
    return outcome.config.value_or(server::ServerConfig{});
  }

  std::map<std::string, YAML::Node> objects_;
};

TEST_F(K8sManifestsTest, DeploymentPortsProbesAndConfig) {
  const YAML::Node container = DeploymentContainer();
  EXPECT_EQ(container["image"].as<std::string>(), "graspd:latest");
  const server::ServerConfig defaults;
  const int grpc = NamedPort(container, "grpc");
  EXPECT_EQ(grpc, PortOf(defaults.listen_address));
  EXPECT_EQ(grpc, 50051);

  const server::ServerConfig config = EffectiveServerConfig();
  EXPECT_EQ(PortOf(config.listen_address), grpc);
  EXPECT_EQ(NamedPort(container, "metrics"), PortOf(config.metrics.listen_address));
  EXPECT_EQ(NamedPort(container, "metrics"), 9464);

  // Kubernetes' gRPC probes cannot speak TLS: graspd-health-probe over TLS on the gRPC port.
  for (const char* probe : {"startupProbe", "readinessProbe", "livenessProbe"}) {
    const std::vector<std::string> command = Strings(container[probe]["exec"]["command"]);
    ASSERT_FALSE(command.empty()) << probe << " is not an exec probe";
    EXPECT_EQ(command[0], "/opt/graspd/bin/graspd-health-probe") << probe;
    const auto flag = [&command](const std::string& name) {
      for (std::size_t i = 0; i + 1 < command.size(); ++i) {
        if (command[i] == name) return command[i + 1];
      }
      return std::string();
    };
    EXPECT_EQ(PortOf(flag("--address")), grpc) << probe;
    EXPECT_TRUE(flag("--tls-ca").starts_with(SecretMount("graspd-tls") + "/")) << probe;
  }
  const YAML::Node pod = Get("Deployment")["spec"]["template"]["spec"];
  EXPECT_GT(pod["terminationGracePeriodSeconds"].as<int>() * 1000, config.drain_timeout_ms);
  EXPECT_TRUE(pod["securityContext"]["runAsNonRoot"].as<bool>());
  EXPECT_GT(pod["securityContext"]["runAsUser"].as<int>(), 0);
  EXPECT_FALSE(container["securityContext"]["allowPrivilegeEscalation"].as<bool>());
  EXPECT_TRUE(container["resources"]["requests"]["cpu"]);  // the HPA's utilisation needs it
  EXPECT_TRUE(container["resources"]["limits"]["memory"]);
}

// The pod network is shared: graspd there is planning only, with TLS and tokens
// from Secrets that only graspd's group can read, and a NetworkPolicy in front.
TEST_F(K8sManifestsTest, GraspdOnThePodNetworkHasTlsTokensAndNoRobotControl) {
  const server::ServerConfig config = EffectiveServerConfig();
  EXPECT_FALSE(config.robot.enabled) << "replicas behind an HPA cannot host robot cells";
  EXPECT_FALSE(config.insecure_robot_control);
  EXPECT_EQ(server::CheckListenExposure(config), std::nullopt)
      << server::CheckListenExposure(config)->ToString();
  const std::string tls = SecretMount("graspd-tls");
  const std::string auth = SecretMount("graspd-tokens");
  ASSERT_FALSE(tls.empty());
  ASSERT_FALSE(auth.empty());
  EXPECT_EQ(config.tls.cert_file, tls + "/tls.crt");
  EXPECT_EQ(config.tls.key_file, tls + "/tls.key");
  EXPECT_EQ(config.auth.tokens_file, auth + "/tokens.yaml");
  const YAML::Node pod = Get("Deployment")["spec"]["template"]["spec"];
  EXPECT_EQ(pod["securityContext"]["fsGroup"].as<int>(),
            pod["securityContext"]["runAsGroup"].as<int>());
  for (const YAML::Node& v : pod["volumes"]) {
    if (!v["secret"]) continue;
    // No bits for others: graspd refuses secret files others can read.
    EXPECT_EQ(v["secret"]["defaultMode"].as<int>() & 07, 0) << v["name"].as<std::string>();
  }
  const YAML::Node policy = Get("NetworkPolicy")["spec"];
  const YAML::Node labels = Get("Deployment")["spec"]["template"]["metadata"]["labels"];
  for (const auto& kv : policy["podSelector"]["matchLabels"]) {
    EXPECT_EQ(labels[kv.first.as<std::string>()].as<std::string>(""), kv.second.as<std::string>());
  }
  EXPECT_EQ(Strings(policy["policyTypes"]), std::vector<std::string>{"Ingress"});
  bool grpc_rule = false;
  for (const YAML::Node& rule : policy["ingress"]) {
    for (const YAML::Node& p : rule["ports"]) {
      if (p["port"].as<std::string>() == "grpc") grpc_rule = true;
    }
  }
  EXPECT_TRUE(grpc_rule);
}

TEST_F(K8sManifestsTest, HeadlessServiceSelectsTheDeployment) {
  const YAML::Node service = Get("Service");
  EXPECT_EQ(service["spec"]["clusterIP"].as<std::string>(), "None");
  const YAML::Node labels = Get("Deployment")["spec"]["template"]["metadata"]["labels"];
  const YAML::Node match = Get("Deployment")["spec"]["selector"]["matchLabels"];
  ASSERT_GT(service["spec"]["selector"].size(), 0u);
  for (const auto& kv : service["spec"]["selector"]) {
    const std::string key = kv.first.as<std::string>();
    EXPECT_EQ(labels[key].as<std::string>(""), kv.second.as<std::string>()) << key;
    EXPECT_EQ(match[key].as<std::string>(""), kv.second.as<std::string>()) << key;
  }
  const server::ServerConfig defaults;
  bool has_grpc = false;
  for (const YAML::Node& p : service["spec"]["ports"]) {
    if (p["name"].as<std::string>() != "grpc") continue;
    has_grpc = true;
    EXPECT_EQ(p["port"].as<int>(), PortOf(defaults.listen_address));
    EXPECT_GT(NamedPort(DeploymentContainer(), p["targetPort"].as<std::string>()), 0);
  }
  EXPECT_TRUE(has_grpc);
}

TEST_F(K8sManifestsTest, HpaTargetsTheDeployment) {
  const YAML::Node hpa = Get("HorizontalPodAutoscaler");
  EXPECT_EQ(hpa["apiVersion"].as<std::string>(), "autoscaling/v2");
  const YAML::Node target = hpa["spec"]["scaleTargetRef"];
  EXPECT_EQ(target["kind"].as<std::string>(), "Deployment");
  EXPECT_EQ(target["apiVersion"].as<std::string>(),
            Get("Deployment")["apiVersion"].as<std::string>());
  EXPECT_EQ(target["name"].as<std::string>(),
            Get("Deployment")["metadata"]["name"].as<std::string>());
  EXPECT_LE(hpa["spec"]["minReplicas"].as<int>(), hpa["spec"]["maxReplicas"].as<int>());
}

TEST_F(K8sManifestsTest, IndexedJobRunsTheBatchCommandSharded) {
  const YAML::Node job = Get("Job")["spec"];
  EXPECT_EQ(job["completionMode"].as<std::string>(), "Indexed");
  const int completions = job["completions"].as<int>();
  EXPECT_GE(completions, 2);
  EXPECT_LE(job["parallelism"].as<int>(), completions);
  const YAML::Node pod = job["template"]["spec"];
  const YAML::Node container = pod["containers"][0];
  std::vector<std::string> args = Strings(container["args"]);
  ASSERT_FALSE(args.empty());
  EXPECT_EQ(args[0], "/opt/graspd/bin/graspctl");
  // TLS and the token come from the Secret graspd-batch-client; the parser reads
  // them, so stand-ins (a PEM-looking CA, a 0600 token) replace the mounted paths.
  const std::string client_mount = SecretMountOf(pod, container, "graspd-batch-client");
  ASSERT_FALSE(client_mount.empty()) << "the Job does not mount graspd-batch-client";
  const fs::path ca = fs::path(::testing::TempDir()) / "k8s_ca.crt";
  const fs::path token = fs::path(::testing::TempDir()) / "k8s_token";
  std::ofstream(ca) << "-----BEGIN CERTIFICATE-----\n";
  std::ofstream(token) << "planner-token-0123456789\n";
  fs::permissions(token, fs::perms::owner_read | fs::perms::owner_write);
  for (std::size_t i = 1; i + 1 < args.size(); ++i) {
    if (args[i] == "--tls-ca" || args[i] == "--token-file") {
      EXPECT_TRUE(args[i + 1].starts_with(client_mount + "/")) << args[i + 1];
      args[i + 1] = (args[i] == "--tls-ca" ? ca : token).string();
    }
  }
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  graspctl::ParseOutcome parsed =
      graspctl::ParseGraspctlArgs(static_cast<int>(argv.size()), argv.data());
  ASSERT_TRUE(parsed.args) << parsed.message;
  const graspctl::GraspctlArgs& a = *parsed.args;
  EXPECT_EQ(a.command, graspctl::Command::kBatch);
  EXPECT_TRUE(a.connection.tls.enabled);
  EXPECT_FALSE(a.connection.token.empty());

  // dns:/// on the headless Service's name and gRPC port: round robin over the pods.
  const YAML::Node service = Get("Service");
  const std::string expected_server =
      "dns:///" + service["metadata"]["name"].as<std::string>() + "." +
      service["metadata"]["namespace"].as<std::string>() +
      ".svc.cluster.local:" + std::to_string(NamedPort(DeploymentContainer(), "grpc"));
  EXPECT_EQ(a.server, expected_server);

  // The shard spec: the Job's index variable, one shard per completion.
  EXPECT_EQ(a.batch.shard_index_env, "JOB_COMPLETION_INDEX");
  EXPECT_EQ(a.batch.shard_count, completions);
  for (int i = 0; i <= completions; ++i) {
    ::setenv("JOB_COMPLETION_INDEX", std::to_string(i).c_str(), 1);
    Result<graspctl::BatchShard> shard = graspctl::ResolveBatchShard(a.batch);
    EXPECT_EQ(shard.ok(), i < completions) << i;
  }
  ::unsetenv("JOB_COMPLETION_INDEX");

  // The manifest, data and results are mounted where the args point.
  const std::string manifest_mount = MountOf(pod, container, "configMap", "graspd-batch-manifest");
  ASSERT_FALSE(manifest_mount.empty());
  EXPECT_TRUE(a.batch.manifest_path.starts_with(manifest_mount + "/")) << a.batch.manifest_path;
  EXPECT_EQ(a.batch.out_dir,
            MountOf(pod, container, "persistentVolumeClaim", "graspd-batch-results"));
  std::string data_dir;
  for (const YAML::Node& e : container["env"]) {
    if (e["name"].as<std::string>() == "GRASPD_DATA_DIR") data_dir = e["value"].as<std::string>();
  }
  EXPECT_EQ(data_dir, MountOf(pod, container, "persistentVolumeClaim", "graspd-data"));
  EXPECT_TRUE(pod["securityContext"]["runAsNonRoot"].as<bool>());
  EXPECT_EQ(Get("Job")["spec"]["template"]["spec"]["containers"][0]["image"].as<std::string>(),
            "graspd:latest");
}

}  // namespace
}  // namespace graspd

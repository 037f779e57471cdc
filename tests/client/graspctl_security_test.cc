// graspctl's TLS and token flags against a real in-process graspd that
// requires TLS (or mutual TLS) and tokens.
#include <sys/stat.h>

#include <cstdlib>

#include <gtest/gtest.h>

#include "client/graspctl/args.h"
#include "tests/client/run_graspctl.h"
#include "tests/server/security/security_test_support.h"
#include "tests/server/test_server.h"

namespace graspd::graspctl {
namespace {

using graspd::testing::TestCertificates;
using testing::RunWords;
namespace st = server::testing;

class GraspctlSecurityTest : public ::testing::Test {
 protected:
  void SetUp() override { unsetenv("GRASPD_TOKEN"); }
  void TearDown() override { unsetenv("GRASPD_TOKEN"); }

  void StartServer(bool mutual) {
    server::ServerConfig config = st::TestConfig();
    config.tls.cert_file = certs_.server_cert();
    config.tls.key_file = certs_.server_key();
    if (mutual) config.tls.client_ca_file = certs_.ca_cert();
    config.auth.tokens_file = st::WriteTokenFile(certs_);
    server_ = std::make_unique<st::TestServer>(config);
  }
  std::string Address() const { return "127.0.0.1:" + std::to_string(server_->server().port()); }
  std::string TokenFile(const std::string& token) const {
    return certs_.WriteFile("graspctl.token", token + "\n");
  }
  // graspctl --server ADDRESS --tls-ca CA <words...>
  int Run(std::vector<std::string> words, std::string* out, std::string* err) const {
    words.insert(words.begin(), {"--server", Address(), "--tls-ca", certs_.ca_cert()});
    return RunWords(words, out, err);
  }

  TestCertificates certs_;
  std::unique_ptr<st::TestServer> server_;
};

TEST_F(GraspctlSecurityTest, TlsFlagsAndTokenFileReachTheServer) {
  StartServer(/*mutual=*/false);
  std::string out, err;
  // Health needs no token.
  EXPECT_EQ(Run({"health"}, &out, &err), 0) << err;
  EXPECT_EQ(out, "SERVING\n");
  const std::string planner = TokenFile(st::kPlannerToken);
  ASSERT_EQ(Run({"--token-file", planner, "plan", "--example", "--json"}, &out, &err), 0) << err;
  EXPECT_NE(out.find("\"grasps\""), std::string::npos);
  ASSERT_EQ(Run({"--token-file", planner, "robots"}, &out, &err), 0) << err;
  // The planner may not pick; no token may not plan.
  EXPECT_EQ(Run({"--token-file", planner, "pick", "--robot", "cell-1", "--example"}, &out, &err),
            1);
  EXPECT_NE(err.find("PERMISSION_DENIED"), std::string::npos) << err;
  EXPECT_EQ(Run({"plan", "--example"}, &out, &err), 1);
  EXPECT_NE(err.find("UNAUTHENTICATED"), std::string::npos) << err;
  // The token from the environment when no --token-file is given.
  setenv("GRASPD_TOKEN", st::kPlannerToken, 1);
  EXPECT_EQ(Run({"plan", "--example"}, &out, &err), 0) << err;
}

TEST_F(GraspctlSecurityTest, PlaintextAndWrongNamesCannotReachATlsServer) {
  StartServer(/*mutual=*/false);
  std::string out, err;
  EXPECT_EQ(RunWords({"--server", Address(), "health"}, &out, &err), 1);
  EXPECT_EQ(Run({"--tls-server-name", "localhost", "health"}, &out, &err), 0) << err;
  EXPECT_EQ(Run({"--tls-server-name", "graspd.other.example", "health"}, &out, &err), 1);
}

TEST_F(GraspctlSecurityTest, MutualTlsNeedsTheClientCertificate) {
  StartServer(/*mutual=*/true);
  std::string out, err;
  EXPECT_EQ(Run({"health"}, &out, &err), 1);
  EXPECT_EQ(Run({"--tls-cert", certs_.rogue_client_cert(), "--tls-key", certs_.rogue_client_key(),
                 "health"},
                &out, &err),
            1);
  EXPECT_EQ(Run({"--tls-cert", certs_.client_cert(), "--tls-key", certs_.client_key(),
                 "--token-file", TokenFile(st::kOperatorToken), "robots"},
                &out, &err),
            0)
      << err;
}

TEST_F(GraspctlSecurityTest, FlagsImplyTlsAndBadFilesAreUsageErrors) {
  std::vector<const char*> argv = {"graspctl", "--tls-server-name", "x", "health"};
  ParseOutcome parsed = ParseGraspctlArgs(static_cast<int>(argv.size()), argv.data());
  ASSERT_TRUE(parsed.args.has_value()) << parsed.message;
  EXPECT_TRUE(parsed.args->connection.tls.enabled);
  argv = {"graspctl", "health"};
  parsed = ParseGraspctlArgs(static_cast<int>(argv.size()), argv.data());
  ASSERT_TRUE(parsed.args.has_value());
  EXPECT_FALSE(parsed.args->connection.tls.enabled);
  EXPECT_EQ(parsed.args->connection.token, "");

  std::string out, err;
  const std::string missing = certs_.dir() + "/missing.pem";
  EXPECT_EQ(RunWords({"--tls-ca", missing, "health"}, &out, &err), 2);
  EXPECT_NE(err.find("--tls-ca: cannot read '" + missing + "'"), std::string::npos) << err;
  EXPECT_EQ(RunWords({"--tls-cert", certs_.client_cert(), "health"}, &out, &err), 2);
  EXPECT_NE(err.find("--tls-key: required with cert_file"), std::string::npos) << err;
  EXPECT_EQ(RunWords({"--token-file", missing, "health"}, &out, &err), 2);
  EXPECT_NE(err.find("--token-file: cannot read"), std::string::npos) << err;
  EXPECT_EQ(RunWords({"--token-file", certs_.WriteFile("empty", "\n"), "health"}, &out, &err), 2);
  EXPECT_NE(err.find("is empty"), std::string::npos) << err;
}

TEST_F(GraspctlSecurityTest, TokenIsNeverSentInPlaintextToTheNetwork) {
  std::string out, err;
  const std::string token = TokenFile(st::kPlannerToken);
  EXPECT_EQ(RunWords({"--server", "graspd.example.internal:50051", "--token-file", token, "health"},
                     &out, &err),
            2);
  EXPECT_NE(err.find("--token-file: the token would be sent in plaintext to "
                     "'graspd.example.internal:50051'"),
            std::string::npos)
      << err;
  setenv("GRASPD_TOKEN", st::kPlannerToken, 1);
  EXPECT_EQ(RunWords({"--server", "10.1.2.3:50051", "health"}, &out, &err), 2);
  EXPECT_NE(err.find("GRASPD_TOKEN: the token would be sent in plaintext to '10.1.2.3:50051'"),
            std::string::npos)
      << err;
  unsetenv("GRASPD_TOKEN");
  // TLS, loopback and unix sockets are fine (parsing only: nothing listens there).
  for (const std::vector<std::string>& words :
       {std::vector<std::string>{"--server", "graspd.example.internal:50051", "--tls-ca",
                                 certs_.ca_cert(), "--token-file", token, "health"},
        std::vector<std::string>{"--server", "127.0.0.1:50051", "--token-file", token, "health"},
        std::vector<std::string>{"--server", "unix:/run/graspd.sock", "--token-file", token,
                                 "health"}}) {
    std::vector<const char*> argv = {"graspctl"};
    for (const std::string& w : words) argv.push_back(w.c_str());
    ParseOutcome parsed = ParseGraspctlArgs(static_cast<int>(argv.size()), argv.data());
    EXPECT_TRUE(parsed.args.has_value()) << words[1] << ": " << parsed.message;
  }
}

TEST_F(GraspctlSecurityTest, KeyAndTokenFilesOpenToOtherUsersAreUsageErrors) {
  std::string out, err;
  const std::string token = TokenFile(st::kPlannerToken);
  ASSERT_EQ(::chmod(token.c_str(), 0644), 0);
  EXPECT_EQ(RunWords({"--token-file", token, "health"}, &out, &err), 2);
  EXPECT_NE(err.find("--token-file: '" + token +
                     "' is open to group or others (mode 0644); chmod 600 it"),
            std::string::npos)
      << err;
  const std::string key = certs_.client_key();
  ASSERT_EQ(::chmod(key.c_str(), 0644), 0);
  EXPECT_EQ(RunWords({"--tls-cert", certs_.client_cert(), "--tls-key", key, "health"}, &out, &err),
            2);
  EXPECT_NE(err.find("--tls-key: '" + key + "' is open to group or others (mode 0644)"),
            std::string::npos)
      << err;
}

}  // namespace
}  // namespace graspd::graspctl

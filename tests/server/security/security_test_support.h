#pragma once
// Shared pieces of the security service tests: a token file with one client per
// role, TLS channel credentials from the test certificates, and calls that
// return only the status.

#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>

#include "tests/support/test_certificates.h"

namespace graspd::server::testing {

inline constexpr char kPlannerToken[] = "planner-token-0123456789";
inline constexpr char kOperatorToken[] = "operator-token-0123456789";
inline constexpr char kBridgeToken[] = "bridge-token-0123456789";

inline std::string WriteTokenFile(const graspd::testing::TestCertificates& certs) {
  // Appended, not a chain of operator+: GCC 12 at -O3 -fPIC reports a false -Warray-bounds in the
  // inlined string moves of such a chain (GCC bug 105329).
  std::string yaml = "tokens:\n";
  const auto add = [&yaml](const char* name, const char* token, const char* role) {
    yaml.append("  - {name: ").append(name).append(", token: \"").append(token);
    yaml.append("\", roles: [").append(role).append("]}\n");
  };
  add("planner-1", kPlannerToken, "planner");
  add("operator-1", kOperatorToken, "operator");
  add("cell-1-bridge", kBridgeToken, "bridge");
  return certs.WriteFile("tokens.yaml", yaml);
}

// TLS towards the test server: the test CA as roots, optionally a client pair.
inline std::shared_ptr<grpc::ChannelCredentials> TlsCredentials(const std::string& ca_file,
                                                                const std::string& cert_file = "",
                                                                const std::string& key_file = "") {
  grpc::SslCredentialsOptions options;
  options.pem_root_certs = graspd::testing::ReadTextFile(ca_file);
  if (!cert_file.empty()) {
    options.pem_cert_chain = graspd::testing::ReadTextFile(cert_file);
    options.pem_private_key = graspd::testing::ReadTextFile(key_file);
  }
  return grpc::SslCredentials(options);
}

// A channel on a connection of its own: graspd binds a connection to the first
// client token used on it, so a test that switches tokens needs one per token.
inline std::shared_ptr<grpc::Channel> OwnConnection(
    const std::string& target,
    std::shared_ptr<grpc::ChannelCredentials> credentials = grpc::InsecureChannelCredentials()) {
  grpc::ChannelArguments args;
  args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
  return grpc::CreateCustomChannel(target, std::move(credentials), args);
}

inline void SetShortDeadline(grpc::ClientContext& context) {
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
}

inline void AddToken(grpc::ClientContext& context, const std::string& token) {
  if (!token.empty()) context.AddMetadata("authorization", "Bearer " + token);
}

}  // namespace graspd::server::testing

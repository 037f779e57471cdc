// graspd-health-probe: the container / orchestrator health check for graspd
// (grpc_health_probe cannot be installed here; docs/architecture.md, Build environment).
//   graspd-health-probe [--address A] [--service S] [--timeout-ms N]
//                       [--tls --tls-ca F --tls-cert F --tls-key F --tls-server-name N]
//   graspd-health-probe --tcp HOST:PORT [--timeout-ms N]
// Asks grpc.health.v1.Health/Check for S ("" = the whole server) with a deadline
// of N ms and prints the answer ("SERVING", "NOT_SERVING", or the failed call's
// status). --tcp only checks that HOST:PORT accepts a TCP connection (for the
// robot simulators, which speak no gRPC) and prints "OPEN" or why not.
// Exit status: 0 when SERVING (or OPEN), 1 otherwise, usage errors included
// (Docker reserves 2 in HEALTHCHECK commands).

#include <chrono>
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "client/graspd_client.h"
#include "client/health_probe/tcp_check.h"

namespace {

using graspd::client::ClientOptions;
using graspd::client::GraspdClient;
using graspd::client::ServingStatus;

constexpr int kHealthy = 0;
constexpr int kUnhealthy = 1;

int ProbeTcp(const std::string& target, std::chrono::milliseconds timeout) {
  const std::size_t colon = target.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == target.size()) {
    std::printf("--tcp: expected HOST:PORT, got '%s'\n", target.c_str());
    return kUnhealthy;
  }
  std::string host = target.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);  // [::1]:port
  }
  const std::string error =
      graspd::client::CheckTcpConnect(host, target.substr(colon + 1), timeout);
  if (!error.empty()) {
    std::printf("CLOSED: %s: %s\n", target.c_str(), error.c_str());
    return kUnhealthy;
  }
  std::printf("OPEN\n");
  return kHealthy;
}

int ProbeGrpc(const ClientOptions& options, const std::string& service) {
  GraspdClient client(options);
  ServingStatus status = ServingStatus::kUnknown;
  const grpc::Status call = client.Health(&status, {}, service);
  if (!call.ok()) {
    std::printf("%s (%s)\n", graspd::client::FormatStatus(call).c_str(), options.address.c_str());
    return kUnhealthy;
  }
  std::printf("%s\n", graspd::client::ServingStatusName(status));
  return status == ServingStatus::kServing ? kHealthy : kUnhealthy;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"graspd-health-probe: exit 0 when graspd's grpc.health.v1 says SERVING"};
  ClientOptions options;
  std::string service, tcp_target;
  int timeout_ms = 2000;
  app.add_option("--address", options.address, "graspd address (host:port or a gRPC target)")
      ->capture_default_str();
  app.add_option("--service", service, "service name to check (\"\" = the whole server)");
  app.add_option("--timeout-ms", timeout_ms, "deadline of the whole check")
      ->check(CLI::Range(1, 600'000))
      ->capture_default_str();
  CLI::Option* tls = app.add_flag("--tls", options.tls.enabled, "connect with TLS");
  app.add_option("--tls-ca", options.tls.ca_file, "PEM roots for the server certificate")
      ->needs(tls);
  app.add_option("--tls-cert", options.tls.cert_file, "PEM client certificate (mutual TLS)")
      ->needs(tls);
  app.add_option("--tls-key", options.tls.key_file, "PEM key of --tls-cert")->needs(tls);
  app.add_option("--tls-server-name", options.tls.server_name, "name checked in the certificate")
      ->needs(tls);
  app.add_option("--tcp", tcp_target, "only check that HOST:PORT accepts a TCP connection");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kHealthy : kUnhealthy;
  }
  const std::chrono::milliseconds timeout{timeout_ms};
  if (!tcp_target.empty()) return ProbeTcp(tcp_target, timeout);
  options.default_deadline = timeout;
  return ProbeGrpc(options, service);
}

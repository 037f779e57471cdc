// The C++ client never sends its token in plaintext off this machine: a
// GraspdClient with a token, no TLS and a network address does not even
// connect (a raw listener on this host's own network address sees nothing),
// while the same client without a token does connect.
#include <arpa/inet.h>
#include <fcntl.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "client/channel_credentials.h"
#include "client/graspd_client.h"

namespace graspd::client {
namespace {

// An IPv4 address of this host that is not loopback, if it has one.
std::optional<std::string> NetworkAddressOfThisHost() {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return std::nullopt;
  std::optional<std::string> found;
  for (ifaddrs* a = list; a != nullptr && !found; a = a->ifa_next) {
    if (a->ifa_addr == nullptr || a->ifa_addr->sa_family != AF_INET) continue;
    const auto* in = reinterpret_cast<const sockaddr_in*>(a->ifa_addr);
    if ((ntohl(in->sin_addr.s_addr) >> 24) == 127) continue;
    char text[INET_ADDRSTRLEN] = {};
    inet_ntop(AF_INET, &in->sin_addr, text, sizeof text);
    found = text;
  }
  freeifaddrs(list);
  return found;
}

// A TCP listener on every interface that never answers; counts connections.
class RawListener {
 public:
  RawListener() {
    fd_ = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_ANY);
    EXPECT_EQ(bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    EXPECT_EQ(listen(fd_, 8), 0);
    socklen_t len = sizeof addr;
    getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
    port_ = ntohs(addr.sin_port);
    fcntl(fd_, F_SETFL, O_NONBLOCK);
  }
  ~RawListener() { close(fd_); }
  int port() const { return port_; }
  // Connections accepted so far (each is closed at once).
  int Accepted() {
    for (int c; (c = accept(fd_, nullptr, nullptr)) >= 0;) {
      close(c);
      ++accepted_;
    }
    return accepted_;
  }

 private:
  int fd_ = -1;
  int port_ = 0;
  int accepted_ = 0;
};

ServingStatus HealthWithin(const ClientOptions& options, std::chrono::milliseconds deadline) {
  GraspdClient client(options);
  CallOptions call;
  call.deadline = deadline;
  ServingStatus status = ServingStatus::kUnknown;
  EXPECT_FALSE(client.Health(&status, call).ok());  // nothing speaks gRPC there
  return status;
}

TEST(ClientTokenTransportTest, ATokenNeverLeavesThisHostInPlaintext) {
  const std::optional<std::string> host = NetworkAddressOfThisHost();
  if (!host) GTEST_SKIP() << "this host has no non-loopback IPv4 address";
  RawListener listener;
  ClientOptions options;
  options.address = *host + ":" + std::to_string(listener.port());
  options.token = "planner-token-0123456789";
  EXPECT_NE(TokenTransportProblem(options.address, options.tls, options.token), "");
  HealthWithin(options, std::chrono::milliseconds(1500));
  EXPECT_EQ(listener.Accepted(), 0) << "the client connected to send its token in plaintext";

  // The same client without a token connects (the listener proves it can).
  options.token.clear();
  HealthWithin(options, std::chrono::milliseconds(1500));
  EXPECT_GT(listener.Accepted(), 0);
}

TEST(ClientTokenTransportTest, LoopbackUnixAndTlsMayCarryATokenWithoutComplaint) {
  ClientTlsOptions plain;
  ClientTlsOptions tls;
  tls.enabled = true;
  const std::string token = "planner-token-0123456789";
  EXPECT_EQ(TokenTransportProblem("127.0.0.1:50051", plain, token), "");
  EXPECT_EQ(TokenTransportProblem("unix:/run/graspd.sock", plain, token), "");
  EXPECT_EQ(TokenTransportProblem("graspd.example.internal:50051", tls, token), "");
  EXPECT_EQ(TokenTransportProblem("graspd.example.internal:50051", plain, ""), "");
  EXPECT_EQ(TokenTransportProblem("graspd.example.internal:50051", plain, token),
            "would be sent in plaintext to 'graspd.example.internal:50051': use TLS (graspd with "
            "tls.cert_file) or a loopback or unix: address");
}

}  // namespace
}  // namespace graspd::client

#include "robot_bridge/ur/primary/primary_client.h"

namespace graspd::ur {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

Result<std::unique_ptr<PrimaryClient>> PrimaryClient::Connect(const std::string& host,
                                                              std::uint16_t port,
                                                              milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  Result<net::TcpStream> stream = net::TcpStream::Connect(host, port, timeout);
  if (!stream.ok()) return stream.error();
  std::unique_ptr<PrimaryClient> client(new PrimaryClient(std::move(stream).value()));
  for (;;) {
    Result<PrimaryPackage> package = client->ReadPackage(deadline);
    if (!package.ok()) {
      Error e = package.error();
      e.message = "waiting for the controller's VERSION message: " + e.message;
      return e;
    }
    if (package->type != kPrimaryRobotMessage) continue;
    Result<std::optional<PrimaryVersion>> version = DecodeVersionMessage(package->body);
    if (!version.ok()) return version.error();
    if (!version->has_value()) continue;
    client->version_ = **version;
    client->controller_version_ = client->version_.ToString();
    return client;
  }
}

MaybeError PrimaryClient::SendScript(const std::string& urscript) {
  if (urscript.empty()) return InvalidArgument("urscript", "empty program");
  if (urscript.back() == '\n') return stream_.WriteAll(urscript);
  return stream_.WriteAll(urscript + "\n");
}

Result<PrimaryPackage> PrimaryClient::ReadPackage(Clock::time_point deadline) {
  for (;;) {
    Result<std::optional<PrimaryPackage>> next = parser_.Next();
    if (!next.ok()) return next.error();
    if (next->has_value()) return std::move(**next);
    const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      return Error{ErrorCode::kDeadlineExceeded, "", "primary interface read timed out"};
    }
    std::uint8_t buffer[4096];
    Result<std::size_t> n = stream_.ReadSome(buffer, sizeof(buffer), left);
    if (!n.ok()) return n.error();
    parser_.Append(std::span<const std::uint8_t>(buffer, *n));
  }
}

Result<PrimaryRobotState> PrimaryClient::ReadState(milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    Result<PrimaryPackage> package = ReadPackage(deadline);
    if (!package.ok()) return package.error();
    if (package->type == kPrimaryRobotState) return DecodeRobotState(package->body);
  }
}

}  // namespace graspd::ur

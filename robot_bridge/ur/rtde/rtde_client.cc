#include "robot_bridge/ur/rtde/rtde_client.h"

#include <array>

namespace graspd::ur {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

Error Refused(const std::string& what) {
  return Error{ErrorCode::kFailedPrecondition, "", "RTDE controller refused " + what};
}

}  // namespace

Result<std::unique_ptr<RtdeClient>> RtdeClient::Connect(const RtdeClientConfig& config) {
  if (!(config.frequency_hz > 0 && config.frequency_hz <= rtde::kMaxFrequencyHz)) {
    return InvalidArgument("frequency_hz", "RTDE output frequency must be in (0, 500] Hz, got " +
                                               std::to_string(config.frequency_hz));
  }
  if (config.output_names.empty()) {
    return InvalidArgument("output_names", "the output recipe needs at least one variable");
  }
  auto stream = net::TcpStream::Connect(config.host, config.port, config.timeout);
  if (!stream.ok()) return stream.error();
  std::unique_ptr<RtdeClient> client(new RtdeClient(config));
  client->stream_ = std::move(*stream);
  if (MaybeError error = client->Handshake()) return *error;
  return client;
}

MaybeError RtdeClient::Handshake() {
  auto version = Request(rtde::PackageType::kRequestProtocolVersion,
                         rtde::EncodeProtocolVersionRequest(rtde::kProtocolVersion));
  if (!version.ok()) return version.error();
  auto accepted = rtde::DecodeAccepted(version->payload);
  if (!accepted.ok()) return accepted.error();
  if (!*accepted) return Refused("protocol version 2");

  auto controller = Request(rtde::PackageType::kGetUrControlVersion, {});
  if (!controller.ok()) return controller.error();
  auto controller_version = rtde::DecodeControllerVersion(controller->payload);
  if (!controller_version.ok()) return controller_version.error();
  controller_version_ = controller_version->ToString();

  rtde::OutputSetupRequest setup{config_.frequency_hz, config_.output_names};
  auto reply_package =
      Request(rtde::PackageType::kSetupOutputs, rtde::EncodeOutputSetupRequest(setup));
  if (!reply_package.ok()) return reply_package.error();
  auto reply = rtde::DecodeSetupReply(reply_package->payload);
  if (!reply.ok()) return reply.error();
  if (reply->types.size() != config_.output_names.size()) {
    return InvalidArgument("setup_outputs",
                           "reply names " + std::to_string(reply->types.size()) + " types for " +
                               std::to_string(config_.output_names.size()) + " variables");
  }
  for (std::size_t i = 0; i < reply->types.size(); ++i) {
    const std::string& name = config_.output_names[i];
    if (reply->types[i] == "NOT_FOUND") {
      return Error{ErrorCode::kNotFound, "output_names",
                   "RTDE output variable '" + name + "' NOT_FOUND"};
    }
    auto type = rtde::ParseDataType(reply->types[i]);
    if (!type) {
      return InvalidArgument("setup_outputs",
                             "unknown type '" + reply->types[i] + "' for '" + name + "'");
    }
    output_types_.push_back(*type);
  }
  if (reply->recipe_id == 0) return Refused("the output recipe");
  recipe_id_ = reply->recipe_id;
  return Start();
}

MaybeError RtdeClient::Send(rtde::PackageType type, std::span<const std::uint8_t> payload) {
  return stream_.WriteAll(rtde::EncodePackage(type, payload));
}

Result<rtde::Package> RtdeClient::ReadPackage(milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  std::array<std::uint8_t, 4096> chunk;
  for (;;) {
    auto next = parser_.Next();
    if (!next.ok()) return next.error();
    if (next->has_value()) return std::move(**next);
    if (shut_down_.load()) return Error{ErrorCode::kFailedPrecondition, "", "connection closed"};
    auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
    if (left.count() < 0) left = milliseconds(0);
    auto n = stream_.ReadSome(chunk.data(), chunk.size(), left);
    if (!n.ok()) {
      if (shut_down_.load()) return Error{ErrorCode::kFailedPrecondition, "", "connection closed"};
      return n.error();
    }
    parser_.Feed(std::span<const std::uint8_t>(chunk.data(), *n));
  }
}

Result<rtde::Package> RtdeClient::Request(rtde::PackageType type,
                                          std::span<const std::uint8_t> payload) {
  if (MaybeError error = Send(type, payload)) return *error;
  const auto deadline = Clock::now() + config_.timeout;
  for (;;) {
    auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
    if (left.count() < 0) {
      return Error{ErrorCode::kDeadlineExceeded, "",
                   std::string("RTDE reply to '") + static_cast<char>(type) + "' timed out"};
    }
    auto package = ReadPackage(left);
    if (!package.ok()) return package.error();
    if (package->type == type) return package;
    if (package->type == rtde::PackageType::kTextMessage) {
      if (auto text = rtde::DecodeTextMessage(package->payload); text.ok()) last_text_ = *text;
    }
    // Data packages sent before the reply (a pause in flight) are dropped.
  }
}

Result<std::vector<rtde::Value>> RtdeClient::ReceiveValues(milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
    if (left.count() < 0) left = milliseconds(0);
    auto package = ReadPackage(left);
    if (!package.ok()) return package.error();
    if (package->type == rtde::PackageType::kTextMessage) {
      if (auto text = rtde::DecodeTextMessage(package->payload); text.ok()) last_text_ = *text;
      continue;
    }
    if (package->type != rtde::PackageType::kDataPackage) continue;
    std::uint8_t recipe_id = 0;
    auto values = rtde::DecodeDataPackage(package->payload, output_types_, &recipe_id);
    if (!values.ok()) return values.error();
    if (recipe_id != recipe_id_) {
      return InvalidArgument("data_package", "recipe id " + std::to_string(recipe_id) +
                                                 " is not the output recipe " +
                                                 std::to_string(recipe_id_));
    }
    packages_received_.fetch_add(1);
    return values;
  }
}

Result<UrState> RtdeClient::Receive(milliseconds timeout) {
  auto values = ReceiveValues(timeout);
  if (!values.ok()) return values.error();
  UrState state;
  for (std::size_t i = 0; i < values->size(); ++i) {
    if (MaybeError error = rtde::ApplyOutputValue(config_.output_names[i], (*values)[i], &state)) {
      return *error;
    }
  }
  return state;
}

MaybeError RtdeClient::Pause() {
  auto reply = Request(rtde::PackageType::kPause, {});
  if (!reply.ok()) return reply.error();
  auto accepted = rtde::DecodeAccepted(reply->payload);
  if (!accepted.ok()) return accepted.error();
  if (!*accepted) return Refused("pause");
  return std::nullopt;
}

MaybeError RtdeClient::Start() {
  auto reply = Request(rtde::PackageType::kStart, {});
  if (!reply.ok()) return reply.error();
  auto accepted = rtde::DecodeAccepted(reply->payload);
  if (!accepted.ok()) return accepted.error();
  if (!*accepted) return Refused("start");
  return std::nullopt;
}

void RtdeClient::Shutdown() {
  shut_down_.store(true);
  stream_.Shutdown();
}

}  // namespace graspd::ur

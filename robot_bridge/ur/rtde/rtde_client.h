#pragma once
// RTDE client (Universal Robots Real-Time Data Exchange, port 30004): the
// bridge's source of controller state. Connect negotiates protocol version 2,
// reads the controller version, sets up one output recipe at frequency_hz and
// starts the stream; Receive returns the next data package as a UrState.
// Errors: kFailedPrecondition "connection closed" when the controller drops
// the link (also mid-package), or when it refuses the protocol version or
// start; kNotFound naming the variable when the controller answers NOT_FOUND
// for an output; kInvalidArgument for a frequency outside (0, 500] Hz or a
// malformed package; kDeadlineExceeded when nothing arrives within a timeout.
// Thread safety: Receive, Pause and Start on one thread; Shutdown and
// packages_received from any thread (Shutdown wakes a blocked Receive, which
// then fails with "connection closed").

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "robot_bridge/net/tcp_socket.h"
#include "robot_bridge/ur/rtde/rtde_data.h"
#include "robot_bridge/ur/rtde/rtde_protocol.h"
#include "robot_bridge/ur/types/ur_types.h"

namespace graspd::ur {

struct RtdeClientConfig {
  std::string host = "127.0.0.1";
  std::uint16_t port = 30004;
  double frequency_hz = 125;
  std::chrono::milliseconds timeout{1000};  // connect and each setup reply
  // The output recipe; UrState fields not in it keep their defaults.
  std::vector<std::string> output_names = rtde::StateRecipe();
};

class RtdeClient {
 public:
  static Result<std::unique_ptr<RtdeClient>> Connect(const RtdeClientConfig& config);

  const std::string& controller_version() const { return controller_version_; }
  const std::vector<rtde::DataType>& output_types() const { return output_types_; }
  std::uint8_t output_recipe_id() const { return recipe_id_; }

  // The next data package of the output recipe (text messages in between are
  // kept as last_text_message()).
  Result<UrState> Receive(std::chrono::milliseconds timeout);
  // The same package as the recipe's raw values, in recipe order.
  Result<std::vector<rtde::Value>> ReceiveValues(std::chrono::milliseconds timeout);

  // RTDE_CONTROL_PACKAGE_PAUSE / START; data packages still in flight before
  // the controller's reply are dropped.
  MaybeError Pause();
  MaybeError Start();

  void Shutdown();
  std::uint64_t packages_received() const { return packages_received_.load(); }
  const rtde::TextMessage& last_text_message() const { return last_text_; }

 private:
  explicit RtdeClient(RtdeClientConfig config) : config_(std::move(config)) {}

  MaybeError Handshake();
  MaybeError Send(rtde::PackageType type, std::span<const std::uint8_t> payload);
  // The next package of any type within timeout.
  Result<rtde::Package> ReadPackage(std::chrono::milliseconds timeout);
  // Sends a request and waits for the reply of the same type, skipping text
  // messages and (when streaming) data packages.
  Result<rtde::Package> Request(rtde::PackageType type, std::span<const std::uint8_t> payload);

  RtdeClientConfig config_;
  net::TcpStream stream_;
  rtde::PackageParser parser_;
  std::string controller_version_;
  std::uint8_t recipe_id_ = 0;
  std::vector<rtde::DataType> output_types_;
  rtde::TextMessage last_text_;
  std::atomic<bool> shut_down_{false};
  std::atomic<std::uint64_t> packages_received_{0};
};

}  // namespace graspd::ur

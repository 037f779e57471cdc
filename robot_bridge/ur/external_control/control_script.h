#pragma once
// graspd's URScript external-control program (our own text): it connects back
// to the bridge's reverse, trajectory and script-command ports, reads a mode
// message from the reverse socket with the watchdog as read timeout (a lapse →
// stopj and the program ends), follows trajectories sent as TRAJECTORY_START +
// points and reports SUCCESS / CANCELED / FAILURE on the trajectory socket.
// The wire formats are in external_control_protocol.h. The simulator runs the
// program by parsing its header (ParseControlScript), so both sides agree on
// one text. Pure functions, thread-safe.

#include <cstdint>
#include <optional>
#include <string>

#include "core/common/result.h"

namespace graspd::ur {

inline constexpr const char* kControlProgramName = "graspd_external_control";

struct ControlScriptParams {
  std::string host;  // where the robot connects back to (IPv4 or host name)
  std::uint16_t reverse_port = 0;
  std::uint16_t trajectory_port = 0;
  std::uint16_t script_command_port = 0;
  std::int32_t read_timeout_ms = 0;  // the watchdog; > 0
};

// The program text. kInvalidArgument ("host", "read_timeout_ms", ports) when a
// value cannot be written into the program safely (a host with characters other
// than letters, digits, '.', '-', ':'; a zero port; a timeout <= 0).
Result<std::string> MakeControlScript(const ControlScriptParams& params);

// std::nullopt when `script` is not our program (any other URScript);
// kInvalidArgument naming the header line when it is ours but malformed.
std::optional<Result<ControlScriptParams>> ParseControlScript(const std::string& script);

}  // namespace graspd::ur

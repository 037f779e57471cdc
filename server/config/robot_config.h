#pragma once
// RobotService settings (config keys robot.*). Plain value type.

#include <cstdint>
#include <string>

#include "core/common/result.h"

namespace graspd::server {

struct RobotServiceConfig {
  bool enabled = true;              // false = planning only: every RobotService call is refused
  int heartbeat_period_ms = 200;    // the server's heartbeats to each bridge
  int heartbeat_timeout_ms = 1000;  // a bridge silent this long is detached (and vice versa)
  int max_robots = 16;              // attached bridges
  // An Attach stream that has not announced its cell this long is ended
  // (DEADLINE_EXCEEDED); until it announces it holds no robot slot.
  int announce_timeout_ms = 5000;
  // EmergencyStop waits this long for the bridge's acknowledgement before it
  // answers delivered = false.
  int emergency_stop_ack_timeout_ms = 1000;
};

// INVALID_ARGUMENT naming "robot.<key>": heartbeat_period_ms < 10, a
// heartbeat_timeout_ms under twice the period, max_robots < 1,
// announce_timeout_ms outside [100, 600000], emergency_stop_ack_timeout_ms
// outside [10, 60000].
inline MaybeError ValidateRobotServiceConfig(const RobotServiceConfig& c) {
  if (c.heartbeat_period_ms < 10) {
    return InvalidArgument("robot.heartbeat_period_ms",
                           std::string("must be at least 10 (got ")
                               .append(std::to_string(c.heartbeat_period_ms))
                               .append(")"));
  }
  if (c.heartbeat_timeout_ms < 2 * c.heartbeat_period_ms) {
    return InvalidArgument("robot.heartbeat_timeout_ms",
                           "must be at least twice robot.heartbeat_period_ms");
  }
  if (c.max_robots < 1) return InvalidArgument("robot.max_robots", "must be at least 1");
  if (c.announce_timeout_ms < 100 || c.announce_timeout_ms > 600000) {
    return InvalidArgument("robot.announce_timeout_ms",
                           std::string("must be in [100, 600000] (got ")
                               .append(std::to_string(c.announce_timeout_ms))
                               .append(")"));
  }
  if (c.emergency_stop_ack_timeout_ms < 10 || c.emergency_stop_ack_timeout_ms > 60000) {
    return InvalidArgument("robot.emergency_stop_ack_timeout_ms",
                           std::string("must be in [10, 60000] (got ")
                               .append(std::to_string(c.emergency_stop_ack_timeout_ms))
                               .append(")"));
  }
  return std::nullopt;
}

}  // namespace graspd::server

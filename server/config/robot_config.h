#pragma once
// RobotService settings (config keys robot.*). Plain value type.

#include <cstdint>
#include <string>

#include "core/common/result.h"

namespace graspd::server {

struct RobotServiceConfig {
  int heartbeat_period_ms = 200;    // the server's heartbeats to each bridge
  int heartbeat_timeout_ms = 1000;  // a bridge silent this long is detached (and vice versa)
  int max_robots = 16;              // attached bridges
};

// INVALID_ARGUMENT naming "robot.<key>": heartbeat_period_ms < 10, a
// heartbeat_timeout_ms under twice the period, max_robots < 1.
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
  return std::nullopt;
}

}  // namespace graspd::server

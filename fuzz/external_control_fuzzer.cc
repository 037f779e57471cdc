// Bytes as the external-control sockets' messages, decoded as the simulated
// robot program decodes them: one reverse-socket message (32 bytes), one
// script command (112 bytes), then trajectory points (84 bytes each) until the
// bytes run out or a point is refused. Invariants: a reverse message encodes
// back to its bytes; accumulated point times never decrease; a trajectory of
// the accepted points, when its times increase, encodes again and decodes to
// the same joint values (the bridge's encoder and the robot's decoder agree).
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/common/check.h"
#include "robot_bridge/ur/external_control/external_control_protocol.h"

namespace ur = graspd::ur;

namespace {

void CheckTrajectoryRoundTrip(const graspd::JointTrajectory& trajectory) {
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    if (!(trajectory[i].time_from_start_s > trajectory[i - 1].time_from_start_s)) return;
  }
  if (trajectory.empty() || !(trajectory[0].time_from_start_s > 0)) return;
  graspd::Result<std::vector<std::uint8_t>> bytes = ur::EncodeTrajectory(trajectory);
  if (!bytes.ok()) return;
  GRASPD_CHECK(bytes->size() == trajectory.size() * ur::kTrajectoryPointBytes);
  double time_s = 0;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const std::span<const std::uint8_t, ur::kTrajectoryPointBytes> point(
        bytes->data() + i * ur::kTrajectoryPointBytes, ur::kTrajectoryPointBytes);
    graspd::Result<graspd::JointTrajectoryPoint> decoded =
        ur::DecodeTrajectoryPoint(point, &time_s);
    GRASPD_CHECK(decoded.ok());
    GRASPD_CHECK(decoded->q == trajectory[i].q);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::span<const std::uint8_t> rest(data, size);
  if (rest.size() < ur::kReverseMessageBytes) return 0;
  const std::span<const std::uint8_t, ur::kReverseMessageBytes> reverse(rest.data(),
                                                                        ur::kReverseMessageBytes);
  const ur::ReverseMessage message = ur::DecodeReverseMessage(reverse);
  const auto encoded = ur::EncodeReverseMessage(message);
  GRASPD_CHECK(std::equal(encoded.begin(), encoded.end(), reverse.begin()));
  (void)ur::ControlModeName(message.mode);
  (void)ur::TrajectoryActionOf(message);
  (void)ur::TrajectoryPointCountOf(message);
  rest = rest.subspan(ur::kReverseMessageBytes);

  if (rest.size() < ur::kScriptCommandBytes) return 0;
  const ur::DecodedScriptCommand command = ur::DecodeScriptCommand(
      std::span<const std::uint8_t, ur::kScriptCommandBytes>(rest.data(), ur::kScriptCommandBytes));
  for (const double value : command.values) GRASPD_CHECK(std::isfinite(value));
  rest = rest.subspan(ur::kScriptCommandBytes);

  graspd::JointTrajectory trajectory;
  double time_s = 0;
  while (rest.size() >= ur::kTrajectoryPointBytes) {
    const double before_s = time_s;
    graspd::Result<graspd::JointTrajectoryPoint> point =
        ur::DecodeTrajectoryPoint(std::span<const std::uint8_t, ur::kTrajectoryPointBytes>(
                                      rest.data(), ur::kTrajectoryPointBytes),
                                  &time_s);
    if (!point.ok()) break;
    GRASPD_CHECK(time_s >= before_s && point->time_from_start_s == time_s);
    trajectory.push_back(*point);
    rest = rest.subspan(ur::kTrajectoryPointBytes);
  }
  CheckTrajectoryRoundTrip(trajectory);
  return 0;
}

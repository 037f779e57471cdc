// Bytes as a UR primary / secondary interface stream, read as the bridge's
// PrimaryClient reads it: PrimaryStreamParser over reads of varying size (the
// first input byte picks the read size), ROBOT_STATE bodies through
// DecodeRobotState and ROBOT_MESSAGE bodies through DecodeVersionMessage.
// Invariants: the packages re-framed are exactly the bytes consumed; a decoded
// state or version, encoded again, decodes to the same values.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "core/common/check.h"
#include "robot_bridge/ur/primary/primary_protocol.h"

namespace ur = graspd::ur;

namespace {

std::vector<std::uint8_t> Frame(const ur::PrimaryPackage& package) {
  const auto length = static_cast<std::uint32_t>(package.body.size() + ur::kPrimaryHeaderBytes);
  std::vector<std::uint8_t> out = {
      static_cast<std::uint8_t>(length >> 24), static_cast<std::uint8_t>(length >> 16),
      static_cast<std::uint8_t>(length >> 8), static_cast<std::uint8_t>(length), package.type};
  out.insert(out.end(), package.body.begin(), package.body.end());
  return out;
}

// The body of the one package in `bytes`, as the stream parser frames it.
ur::PrimaryPackage Unframe(const std::vector<std::uint8_t>& bytes) {
  ur::PrimaryStreamParser parser;
  parser.Append(bytes);
  graspd::Result<std::optional<ur::PrimaryPackage>> package = parser.Next();
  GRASPD_CHECK(package.ok() && package->has_value());
  return **package;
}

template <typename Array>
bool SameBits(const Array& a, const Array& b) {
  return std::memcmp(a.data(), b.data(), sizeof(a[0]) * a.size()) == 0;
}

void CheckRobotState(const ur::PrimaryPackage& package) {
  graspd::Result<ur::PrimaryRobotState> state = ur::DecodeRobotState(package.body);
  if (!state.ok()) return;
  graspd::Result<ur::PrimaryRobotState> again =
      ur::DecodeRobotState(Unframe(ur::EncodeRobotState(*state)).body);
  GRASPD_CHECK(again.ok());
  GRASPD_CHECK(again->has_mode_data && again->has_joint_data && again->has_cartesian_info);
  GRASPD_CHECK(again->timestamp_us == state->timestamp_us);
  GRASPD_CHECK(again->robot_mode == state->robot_mode);
  GRASPD_CHECK(again->power_on == state->power_on);
  GRASPD_CHECK(SameBits(again->q_actual, state->q_actual));
  GRASPD_CHECK(SameBits(again->q_target, state->q_target));
  GRASPD_CHECK(SameBits(again->qd_actual, state->qd_actual));
  GRASPD_CHECK(SameBits(again->tcp_pose, state->tcp_pose));
}

void CheckRobotMessage(const ur::PrimaryPackage& package) {
  graspd::Result<std::optional<ur::PrimaryVersion>> version =
      ur::DecodeVersionMessage(package.body);
  if (!version.ok() || !*version) return;
  const ur::PrimaryVersion& v = **version;
  if (v.project_name.size() > 127) return;  // the encoder truncates longer names
  graspd::Result<std::optional<ur::PrimaryVersion>> again =
      ur::DecodeVersionMessage(Unframe(ur::EncodeVersionMessage(v, 0)).body);
  GRASPD_CHECK(again.ok() && again->has_value());
  GRASPD_CHECK((*again)->ToString() == v.ToString());
  GRASPD_CHECK((*again)->project_name == v.project_name);
  GRASPD_CHECK((*again)->build_date == v.build_date);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t read_size = 1 + data[0] % 64;
  const std::span<const std::uint8_t> stream(data + 1, size - 1);
  ur::PrimaryStreamParser parser;
  std::vector<std::uint8_t> reframed;
  bool failed = false;
  for (std::size_t at = 0; at < stream.size() && !failed; at += read_size) {
    parser.Append(stream.subspan(at, std::min(read_size, stream.size() - at)));
    for (;;) {
      graspd::Result<std::optional<ur::PrimaryPackage>> next = parser.Next();
      if (!next.ok()) {
        failed = true;  // unrecoverable framing: the client drops the connection
        break;
      }
      if (!*next) break;
      if ((*next)->type == ur::kPrimaryRobotState) CheckRobotState(**next);
      if ((*next)->type == ur::kPrimaryRobotMessage) CheckRobotMessage(**next);
      const std::vector<std::uint8_t> bytes = Frame(**next);
      reframed.insert(reframed.end(), bytes.begin(), bytes.end());
    }
  }
  GRASPD_CHECK(reframed.size() <= stream.size());
  GRASPD_CHECK(std::equal(reframed.begin(), reframed.end(), stream.begin()));
  return 0;
}

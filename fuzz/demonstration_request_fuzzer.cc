// Bytes as a whole AnalyzeDemonstration stream: varint-delimited
// AnalyzeDemonstrationRequest messages (fuzz/delimited_messages.h) through
// DemonstrationStream as the reactor drives it — the set-up (camera, marker
// dictionary, part meshes OBJ / PLY / STL, glove, radii, sampling), frames
// (PNG / JPEG decoded, markers detected), glove samples, object poses — then
// End(). Limits are small so that a case stays fast. Invariants: a refused
// message names what it refused; every answer is progress or, last, the
// result, whose parts are the set-up's.
#include <cstdint>
#include <string_view>

#include "core/common/check.h"
#include "fuzz/delimited_messages.h"
#include "graspd/v1/demonstration_service.pb.h"
#include "server/demonstration/demonstration_stream.h"

namespace {

graspd::DemonstrationLimits SmallLimits() {
  graspd::DemonstrationLimits limits;
  limits.max_mesh_bytes = 64 << 10;
  limits.max_frame_bytes = 64 << 10;
  limits.max_frames = 64;
  limits.max_parts = 4;
  limits.max_fingers = 5;
  limits.max_points_per_part = 2000;
  limits.default_points_per_part = 500;
  limits.max_pending_frames = 16;
  return limits;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const graspd::DemonstrationLimits limits = SmallLimits();
  graspd::server::DemonstrationStream stream(limits);
  bool result_sent = false;
  const auto sink = [&](graspd::v1::AnalyzeDemonstrationResponse response) {
    GRASPD_CHECK(!result_sent);
    GRASPD_CHECK(response.has_progress() || response.has_result());
    if (response.has_result()) {
      result_sent = true;
      GRASPD_CHECK(static_cast<std::size_t>(response.result().parts_size()) == stream.part_count());
    }
  };
  std::string_view in(reinterpret_cast<const char*>(data), size);
  std::string_view body;
  for (int count = 0; count < 64 && graspd::fuzz::NextDelimitedMessage(in, body); ++count) {
    graspd::v1::AnalyzeDemonstrationRequest request;
    if (!request.ParseFromArray(body.data(), static_cast<int>(body.size()))) return 0;
    if (graspd::MaybeError e = stream.Handle(request, sink)) {
      GRASPD_CHECK(!e->field.empty() || !e->message.empty());
      return 0;
    }
    if (request.has_finish()) break;
  }
  if (graspd::MaybeError e = stream.End(sink)) {
    GRASPD_CHECK(!e->field.empty() || !e->message.empty());
    return 0;
  }
  GRASPD_CHECK(result_sent);
  return 0;
}

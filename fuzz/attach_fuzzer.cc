// Bytes as a whole Attach stream from a bridge: varint-delimited AttachRequest
// messages (fuzz/delimited_messages.h) into the RobotRegistry as the Attach
// reactor feeds it — the cell announcement (validated by Attach), then arm
// states, job progress and heartbeats — with a Pick's job started in between
// so that progress has a job to report on. Invariants: a refused announcement
// names its field and leaves the registry empty; an accepted one is listed and
// its job's listener hears at most one terminal progress; Detach empties it.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "core/common/check.h"
#include "fuzz/delimited_messages.h"
#include "graspd/v1/robot_service.pb.h"
#include "server/robot/robot_registry.h"

namespace {

class CountingLink : public graspd::server::RobotLink {
 public:
  bool Send(graspd::v1::AttachResponse) override {
    ++sent;
    return true;
  }
  void Close(graspd::ErrorCode, const std::string&) override { closed = true; }
  int sent = 0;
  bool closed = false;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  graspd::server::RobotRegistry registry(/*max_robots=*/2);
  auto link = std::make_shared<CountingLink>();
  std::string_view in(reinterpret_cast<const char*>(data), size);
  std::string_view body;
  std::string robot;
  std::uint64_t generation = 0;
  int terminal_calls = 0;
  for (int count = 0; count < 64 && graspd::fuzz::NextDelimitedMessage(in, body); ++count) {
    graspd::v1::AttachRequest request;
    if (!request.ParseFromArray(body.data(), static_cast<int>(body.size()))) break;
    if (robot.empty()) {
      if (!request.has_announce()) break;
      graspd::Result<std::uint64_t> attached = registry.Attach(request.announce(), link);
      if (!attached.ok()) {
        GRASPD_CHECK(!attached.error().field.empty());
        GRASPD_CHECK(registry.size() == 0);
        return 0;
      }
      robot = request.announce().robot_name();
      generation = *attached;
      GRASPD_CHECK(registry.size() == 1 && registry.Cell(robot).ok());
      graspd::v1::PickJob job;
      job.add_grasps()->set_opening_m(0.05);
      (void)registry.StartJob(robot, job, [&](const graspd::v1::JobProgress&, bool terminal) {
        if (terminal) ++terminal_calls;
      });
      continue;
    }
    registry.NoteMessage(robot, generation);
    if (request.has_arm_state()) registry.UpdateArmState(robot, request.arm_state());
    if (request.has_progress()) registry.ReportProgress(robot, request.progress());
  }
  if (robot.empty()) return 0;
  GRASPD_CHECK(registry.List().size() == 1);
  registry.Detach(robot, generation, "the stream ended");
  GRASPD_CHECK(registry.size() == 0);
  GRASPD_CHECK(terminal_calls <= 1);
  return 0;
}

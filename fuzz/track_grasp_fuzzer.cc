// Bytes as a whole TrackGrasp stream (varint-delimited TrackGraspRequest
// messages): the set-up through TrackGraspSession::Create, then each frame
// (RGB-D images, camera pose, time) through AddFrame, as the reactor does.
// fuzz/session_stream_fuzz.h has the loop and the invariant.
#include "fuzz/session_stream_fuzz.h"
#include "graspd/v1/grasp_planning_service.pb.h"
#include "server/planning/track_grasp_session.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using graspd::server::TrackGraspSession;
  return graspd::fuzz::FuzzSessionStream<graspd::v1::TrackGraspRequest>(
      data, size, &TrackGraspSession::Create,
      [](TrackGraspSession& session, const graspd::v1::TrackGraspRequest& request) {
        return session.AddFrame(request.frame());
      });
}

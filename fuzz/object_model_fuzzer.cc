// Bytes as a whole BuildObjectModel stream (varint-delimited
// BuildObjectModelRequest messages): the set-up through
// ObjectModelSession::Create, then each view (RGB-D frame or packed cloud,
// camera pose) through AddView, as the reactor does.
// fuzz/session_stream_fuzz.h has the loop and the invariant.
#include "fuzz/session_stream_fuzz.h"
#include "graspd/v1/grasp_planning_service.pb.h"
#include "server/planning/object_model_session.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using graspd::server::ObjectModelSession;
  return graspd::fuzz::FuzzSessionStream<graspd::v1::BuildObjectModelRequest>(
      data, size, &ObjectModelSession::Create,
      [](ObjectModelSession& session, const graspd::v1::BuildObjectModelRequest& request) {
        return session.AddView(request.view());
      });
}

#pragma once
// The two set-up-then-items streams of GraspPlanningService, as
// SessionStreamReactor traits.

#include "graspd/v1/grasp_planning_service.pb.h"
#include "server/calls/session_stream_reactor.h"
#include "server/planning/object_model_session.h"
#include "server/planning/track_grasp_session.h"

namespace graspd::server {

struct BuildObjectModelTraits {
  using Request = v1::BuildObjectModelRequest;
  using Response = v1::BuildObjectModelResponse;
  using Session = ObjectModelSession;
  static constexpr char kMethod[] = "/graspd.v1.GraspPlanningService/BuildObjectModel";
  static bool IsSetup(const Request& r) { return r.has_setup(); }
  static const v1::BuildObjectModelSetup& Setup(const Request& r) { return r.setup(); }
  static bool HasItem(const Request& r) { return r.has_view(); }
  static Result<Response> Add(Session& s, const Request& r) { return s.AddView(r.view()); }
};

struct TrackGraspTraits {
  using Request = v1::TrackGraspRequest;
  using Response = v1::TrackGraspResponse;
  using Session = TrackGraspSession;
  static constexpr char kMethod[] = "/graspd.v1.GraspPlanningService/TrackGrasp";
  static bool IsSetup(const Request& r) { return r.has_setup(); }
  static const v1::TrackGraspSetup& Setup(const Request& r) { return r.setup(); }
  static bool HasItem(const Request& r) { return r.has_frame(); }
  static Result<Response> Add(Session& s, const Request& r) { return s.AddFrame(r.frame()); }
};

using BuildObjectModelReactor = SessionStreamReactor<BuildObjectModelTraits>;
using TrackGraspReactor = SessionStreamReactor<TrackGraspTraits>;

}  // namespace graspd::server

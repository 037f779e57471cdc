#pragma once
// One DeleteScene call: removes the scene the calling client (ClientIdentity)
// uploaded under request.scene_name and answers the bytes it freed.
// NOT_FOUND for an unknown name and for another client's scene alike (its
// existence is not revealed); INVALID_ARGUMENT ("scene_name") for an empty or
// malformed name. Counts against limits.max_in_flight_per_client. Runs on the
// gRPC thread (no parsing, one map erase).

#include <grpcpp/grpcpp.h>

#include "graspd/v1/grasp_planning_service.pb.h"
#include "server/calls/service_context.h"

namespace graspd::server {

grpc::ServerUnaryReactor* DeleteScene(ServiceContext& service, grpc::CallbackServerContext* context,
                                      const v1::DeleteSceneRequest& request,
                                      v1::DeleteSceneResponse& response);

}  // namespace graspd::server

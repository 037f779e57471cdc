#pragma once
// graspd.v1.GraspPlanningService on gRPC's callback API: each call gets its own
// reactor (plan_grasps_reactor.h, upload_scene_reactor.h, delete_scene.h, stream_session_traits.h)
// sharing one ServiceContext. Thread-safe.

#include <grpcpp/grpcpp.h>

#include "graspd/v1/grasp_planning_service.grpc.pb.h"
#include "server/calls/service_context.h"

namespace graspd::server {

class GraspPlanningServiceImpl final : public v1::GraspPlanningService::CallbackService {
 public:
  explicit GraspPlanningServiceImpl(ServiceContext& context) : context_(context) {}

  grpc::ServerUnaryReactor* PlanGrasps(grpc::CallbackServerContext* context,
                                       const v1::PlanGraspsRequest* request,
                                       v1::PlanGraspsResponse* response) override;
  grpc::ServerReadReactor<v1::UploadSceneRequest>* UploadScene(
      grpc::CallbackServerContext* context, v1::UploadSceneResponse* response) override;
  grpc::ServerUnaryReactor* DeleteScene(grpc::CallbackServerContext* context,
                                        const v1::DeleteSceneRequest* request,
                                        v1::DeleteSceneResponse* response) override;
  grpc::ServerBidiReactor<v1::BuildObjectModelRequest, v1::BuildObjectModelResponse>*
  BuildObjectModel(grpc::CallbackServerContext* context) override;
  grpc::ServerBidiReactor<v1::TrackGraspRequest, v1::TrackGraspResponse>* TrackGrasp(
      grpc::CallbackServerContext* context) override;

 private:
  ServiceContext& context_;
};

}  // namespace graspd::server

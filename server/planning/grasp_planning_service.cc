#include "server/planning/grasp_planning_service.h"

#include "server/planning/delete_scene.h"
#include "server/planning/plan_grasps_reactor.h"
#include "server/planning/stream_session_traits.h"
#include "server/planning/upload_scene_reactor.h"

namespace graspd::server {

grpc::ServerUnaryReactor* GraspPlanningServiceImpl::PlanGrasps(grpc::CallbackServerContext* context,
                                                               const v1::PlanGraspsRequest* request,
                                                               v1::PlanGraspsResponse* response) {
  return new PlanGraspsReactor(context_, context, request, response);  // deletes itself
}

grpc::ServerReadReactor<v1::UploadSceneRequest>* GraspPlanningServiceImpl::UploadScene(
    grpc::CallbackServerContext* context, v1::UploadSceneResponse* response) {
  return new UploadSceneReactor(context_, context, response);  // deletes itself
}

grpc::ServerUnaryReactor* GraspPlanningServiceImpl::DeleteScene(
    grpc::CallbackServerContext* context, const v1::DeleteSceneRequest* request,
    v1::DeleteSceneResponse* response) {
  return server::DeleteScene(context_, context, *request, *response);
}

grpc::ServerBidiReactor<v1::BuildObjectModelRequest, v1::BuildObjectModelResponse>*
GraspPlanningServiceImpl::BuildObjectModel(grpc::CallbackServerContext* context) {
  return new BuildObjectModelReactor(context_, context);  // deletes itself
}

grpc::ServerBidiReactor<v1::TrackGraspRequest, v1::TrackGraspResponse>*
GraspPlanningServiceImpl::TrackGrasp(grpc::CallbackServerContext* context) {
  return new TrackGraspReactor(context_, context);  // deletes itself
}

}  // namespace graspd::server

#include "server/planning/delete_scene.h"

#include <string>

#include "server/calls/call_log.h"
#include "server/calls/request_id.h"
#include "server/conversion/status_mapping.h"
#include "server/planning/upload_scene_reactor.h"
#include "server/security/client_identity.h"

namespace graspd::server {
namespace {

Result<std::int64_t> Delete(ServiceContext& service, const grpc::CallbackServerContext& context,
                            const std::string& name) {
  Result<AdmissionTicket> ticket = service.AdmitCall(context);
  if (!ticket.ok()) return ticket.error();
  if (MaybeError e = ValidateSceneName(name)) {
    e->field = "scene_name";  // ValidateSceneName speaks of the upload header
    return *e;
  }
  return service.scenes.Delete(ClientIdentity(context), name);
}

}  // namespace

grpc::ServerUnaryReactor* DeleteScene(ServiceContext& service, grpc::CallbackServerContext* context,
                                      const v1::DeleteSceneRequest& request,
                                      v1::DeleteSceneResponse& response) {
  CallLog log(service.logger, "/graspd.v1.GraspPlanningService/DeleteScene", RequestIdFor(*context),
              context->peer());
  context->AddTrailingMetadata(kRequestIdKey, log.request_id());
  log.Add({"scene_name", request.scene_name()});
  Result<std::int64_t> freed = Delete(service, *context, request.scene_name());
  grpc::Status status = grpc::Status::OK;
  if (freed.ok()) {
    response.set_freed_bytes(static_cast<std::uint64_t>(*freed));
    log.Add({"freed_bytes", *freed});
  } else {
    status = ToGrpcStatus(freed.error());
  }
  log.Finish(status);
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  reactor->Finish(status);
  return reactor;
}

}  // namespace graspd::server

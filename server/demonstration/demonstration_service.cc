#include "server/demonstration/demonstration_service.h"

#include "server/demonstration/analyze_demonstration_reactor.h"

namespace graspd::server {

grpc::ServerBidiReactor<v1::AnalyzeDemonstrationRequest, v1::AnalyzeDemonstrationResponse>*
DemonstrationServiceImpl::AnalyzeDemonstration(grpc::CallbackServerContext* context) {
  return new AnalyzeDemonstrationReactor(context_, limits_, context);  // deletes itself
}

}  // namespace graspd::server

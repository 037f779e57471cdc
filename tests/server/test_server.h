#pragma once
// A real graspd server in-process on 127.0.0.1:<free port> with a channel and
// stub to it, plus request builders over the shared real data. For service
// tests only.

#include <memory>
#include <sstream>
#include <string>

#include <grpcpp/grpcpp.h>

#include "graspd/v1/grasp_planning_service.grpc.pb.h"
#include "server/graspd_server.h"

namespace graspd::server::testing {

// Loopback, port 0, 2 workers, small limits suited to tests.
ServerConfig TestConfig();

class TestServer {
 public:
  explicit TestServer(ServerConfig config = TestConfig(), ServiceHooks hooks = {});
  ~TestServer();

  GraspdServer& server() { return *server_; }
  v1::GraspPlanningService::Stub& stub() { return *stub_; }
  std::shared_ptr<grpc::Channel> channel() const { return channel_; }
  std::string address() const;
  // Everything logged so far.
  std::string log_text() const { return log_.str(); }

 private:
  std::ostringstream log_;
  std::unique_ptr<GraspdServer> server_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::GraspPlanningService::Stub> stub_;
};

// grpc.health.v1.Health/Check through a generic stub (no generated health code
// needed): the ServingStatus number (1 SERVING, 2 NOT_SERVING, 3
// SERVICE_UNKNOWN), or -1 when the call itself failed.
int CheckHealth(const std::shared_ptr<grpc::Channel>& channel, const std::string& service);

// PlanGraspsRequest with the PCD file's bytes as cloud_file.
v1::PlanGraspsRequest CloudFileRequest(const std::string& pcd_bytes);
// PlanGraspsRequest with the file decoded and re-encoded by PackCloud; empty
// request when the file cannot be read.
v1::PlanGraspsRequest PackedCloudRequest(const std::string& pcd_bytes);

}  // namespace graspd::server::testing

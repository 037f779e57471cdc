#include "tests/server/test_server.h"

#include <google/protobuf/io/coded_stream.h>
#include <grpcpp/generic/generic_stub.h>

#include <cstdio>
#include <future>

#include "core/io/cloud_file.h"
#include "core/io/packed_cloud.h"

namespace graspd::server::testing {

ServerConfig TestConfig() {
  ServerConfig config;
  config.listen_address = "127.0.0.1:0";
  config.worker_threads = 2;
  config.queue_capacity = 4;
  config.drain_timeout_ms = 1000;
  config.log_level = "info";
  return config;
}

TestServer::TestServer(ServerConfig config, ServiceHooks hooks) {
  auto logger = std::make_shared<StructuredLogger>(config.log_format, config.log_level, &log_);
  server_ = std::make_unique<GraspdServer>(std::move(config), logger, std::move(hooks));
  Result<int> port = server_->Start();
  if (!port.ok()) std::fprintf(stderr, "test server: %s\n", port.error().ToString().c_str());
  GRASPD_CHECK_MSG(port.ok(), "test server failed to start");
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(-1);
  channel_ = grpc::CreateCustomChannel(address(), grpc::InsecureChannelCredentials(), args);
  stub_ = v1::GraspPlanningService::NewStub(channel_);
}

TestServer::~TestServer() { server_->Shutdown(); }

std::string TestServer::address() const { return "127.0.0.1:" + std::to_string(server_->port()); }

int CheckHealth(const std::shared_ptr<grpc::Channel>& channel, const std::string& service) {
  // HealthCheckRequest { string service = 1; }
  std::string request_bytes;
  {
    google::protobuf::io::StringOutputStream raw(&request_bytes);
    google::protobuf::io::CodedOutputStream out(&raw);
    out.WriteTag(0x0A);
    out.WriteVarint32(static_cast<std::uint32_t>(service.size()));
    out.WriteString(service);
  }
  grpc::Slice slice(request_bytes);
  grpc::ByteBuffer request(&slice, 1);
  grpc::ByteBuffer response;
  grpc::GenericStub stub(channel);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
  std::promise<grpc::Status> done;
  stub.UnaryCall(&context, "/grpc.health.v1.Health/Check", grpc::StubOptions(), &request, &response,
                 [&done](grpc::Status s) { done.set_value(std::move(s)); });
  if (!done.get_future().get().ok()) return -1;
  std::vector<grpc::Slice> slices;
  if (!response.Dump(&slices).ok()) return -1;
  std::string bytes;
  for (const grpc::Slice& s : slices)
    bytes.append(reinterpret_cast<const char*>(s.begin()), s.size());
  // HealthCheckResponse { ServingStatus status = 1; }; absent = UNKNOWN (0).
  google::protobuf::io::CodedInputStream in(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                            static_cast<int>(bytes.size()));
  std::uint32_t status = 0;
  while (std::uint32_t tag = in.ReadTag()) {
    if (tag == 0x08) {
      if (!in.ReadVarint32(&status)) return -1;
    } else {
      return -1;
    }
  }
  return static_cast<int>(status);
}

v1::PlanGraspsRequest CloudFileRequest(const std::string& pcd_bytes) {
  v1::PlanGraspsRequest request;
  request.mutable_cloud_file()->set_format(v1::CLOUD_FILE_FORMAT_PCD);
  request.mutable_cloud_file()->set_data(pcd_bytes);
  request.mutable_cloud_file()->set_frame_id("camera");
  request.set_planner(v1::PLANNER_BOX);
  return request;
}

v1::PlanGraspsRequest PackedCloudRequest(const std::string& pcd_bytes) {
  v1::PlanGraspsRequest request;
  Result<PointCloud> cloud = ReadPcd(pcd_bytes);
  if (!cloud.ok()) return request;
  cloud->frame_id = "camera";
  const PackedCloud packed = PackCloud(*cloud);
  v1::PackedPointCloud& out = *request.mutable_cloud();
  out.set_frame_id(packed.frame_id);
  out.set_width(packed.width);
  out.set_height(packed.height);
  out.set_point_step_bytes(packed.point_step_bytes);
  out.set_row_step_bytes(packed.row_step_bytes);
  out.set_data(packed.data);
  for (const PackedField& f : packed.fields) {
    v1::PointField& field = *out.add_fields();
    field.set_name(f.name);
    field.set_offset_bytes(f.offset_bytes);
    field.set_count(f.count);
    // PackedFieldType lists the types in the proto's order, one higher there.
    field.set_type(static_cast<v1::PointFieldType>(static_cast<int>(f.type) + 1));
  }
  request.set_planner(v1::PLANNER_BOX);
  return request;
}

}  // namespace graspd::server::testing

#include "tests/server/demonstration/demonstration_stream.h"

#include <chrono>
#include <cstring>
#include <thread>

namespace graspd::server::testing {

StreamOutcome RunDemonstration(const std::shared_ptr<grpc::Channel>& channel,
                               const std::vector<v1::AnalyzeDemonstrationRequest>& requests) {
  auto stub = v1::DemonstrationService::NewStub(channel);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
  auto stream = stub->AnalyzeDemonstration(&context);
  std::thread writer([&] {
    for (const v1::AnalyzeDemonstrationRequest& request : requests) {
      if (!stream->Write(request)) break;
    }
    stream->WritesDone();
  });
  StreamOutcome out;
  v1::AnalyzeDemonstrationResponse response;
  while (stream->Read(&response)) {
    if (response.has_progress()) out.progress.push_back(response.progress());
    if (response.has_result()) out.result = response.result();
  }
  writer.join();
  out.status = stream->Finish();
  return out;
}

v1::Pose ProtoPose(const Pose& pose) {
  v1::Pose out;
  out.mutable_position()->set_x(pose.translation().x());
  out.mutable_position()->set_y(pose.translation().y());
  out.mutable_position()->set_z(pose.translation().z());
  const Eigen::Quaterniond q(pose.rotation());
  out.mutable_orientation()->set_x(q.x());
  out.mutable_orientation()->set_y(q.y());
  out.mutable_orientation()->set_z(q.z());
  out.mutable_orientation()->set_w(q.w());
  return out;
}

v1::AnalyzeDemonstrationRequest SetupRequest(const v1::DemonstrationSetup& setup) {
  v1::AnalyzeDemonstrationRequest request;
  *request.mutable_setup() = setup;
  return request;
}

v1::AnalyzeDemonstrationRequest FinishRequest() {
  v1::AnalyzeDemonstrationRequest request;
  request.mutable_finish();
  return request;
}

v1::AnalyzeDemonstrationRequest FrameRequest(double t_s, const std::string& png) {
  v1::AnalyzeDemonstrationRequest request;
  request.mutable_frame()->set_timestamp_s(t_s);
  request.mutable_frame()->mutable_image()->set_encoding(v1::IMAGE_ENCODING_PNG);
  request.mutable_frame()->mutable_image()->set_data(png);
  return request;
}

v1::AnalyzeDemonstrationRequest GloveRequest(double t_s, const std::vector<Eigen::Vector3d>& p_GF) {
  v1::AnalyzeDemonstrationRequest request;
  request.mutable_glove_sample()->set_timestamp_s(t_s);
  for (const Eigen::Vector3d& p : p_GF) {
    v1::Vector3* v = request.mutable_glove_sample()->add_fingertips_m();
    v->set_x(p.x());
    v->set_y(p.y());
    v->set_z(p.z());
  }
  return request;
}

std::vector<Eigen::Vector3f> ModelPoints(const v1::PartMaps& part) {
  const v1::PackedPointCloud& cloud = part.model_points();
  std::vector<Eigen::Vector3f> points(cloud.width() * cloud.height());
  const std::string& data = cloud.data();
  for (std::size_t i = 0; i < points.size(); ++i) {
    float xyz[3];
    std::memcpy(xyz, data.data() + i * cloud.point_step_bytes(), sizeof(xyz));
    points[i] = Eigen::Vector3f(xyz[0], xyz[1], xyz[2]);
  }
  return points;
}

}  // namespace graspd::server::testing

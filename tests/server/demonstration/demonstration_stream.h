#pragma once
// Drives one AnalyzeDemonstration stream over a real channel: a writer thread
// sends the requests (stopping at the first failed write) and half-closes;
// this thread reads every response. For service tests.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "core/common/geometry.h"
#include "graspd/v1/demonstration_service.grpc.pb.h"

namespace graspd::server::testing {

struct StreamOutcome {
  grpc::Status status;
  std::vector<v1::DemonstrationProgress> progress;
  std::optional<v1::DemonstrationResult> result;
};

StreamOutcome RunDemonstration(const std::shared_ptr<grpc::Channel>& channel,
                               const std::vector<v1::AnalyzeDemonstrationRequest>& requests);

// Builders.
v1::Pose ProtoPose(const Pose& pose);
v1::AnalyzeDemonstrationRequest SetupRequest(const v1::DemonstrationSetup& setup);
v1::AnalyzeDemonstrationRequest FinishRequest();
v1::AnalyzeDemonstrationRequest FrameRequest(double t_s, const std::string& png);
v1::AnalyzeDemonstrationRequest GloveRequest(double t_s, const std::vector<Eigen::Vector3d>& p_GF);

// Model points of a result part, decoded (float32 x y z records).
std::vector<Eigen::Vector3f> ModelPoints(const v1::PartMaps& part);

}  // namespace graspd::server::testing

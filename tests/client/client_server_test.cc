// GraspdClient and graspctl's commands against a real in-process GraspdServer
// on loopback.
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "client/graspctl/commands.h"
#include "client/graspctl/plan_request.h"
#include "client/graspd_client.h"
#include "core/io/cloud_file.h"
#include "core/scene/synthetic_tabletop_scene.h"
#include "server/graspd_server.h"
#include "tests/client/run_graspctl.h"
#include "tests/support/test_data.h"

namespace graspd {
namespace {

class ClientServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    server::ServerConfig config;
    config.listen_address = "127.0.0.1:0";
    config.worker_threads = 2;
    config.log_level = "warn";
    config.drain_timeout_ms = 500;
    server_ = std::make_unique<server::GraspdServer>(config);
    Result<int> port = server_->Start();
    ASSERT_TRUE(port.ok()) << port.error().ToString();
    address_ = "127.0.0.1:" + std::to_string(*port);
    client::ClientOptions options;
    options.address = address_;
    client_ = std::make_unique<client::GraspdClient>(options);
  }
  void TearDown() override {
    if (server_) server_->Shutdown();
  }

  graspd::v1::PlanGraspsRequest ExampleRequest() {
    graspctl::PlanArgs args;
    args.scene.example = true;
    auto loaded = graspctl::LoadPlan(args, false);
    EXPECT_TRUE(loaded.ok());
    return loaded->request;
  }

  graspctl::GraspctlArgs Args(graspctl::Command command) {
    graspctl::GraspctlArgs a;
    a.server = address_;
    a.command = command;
    return a;
  }

  std::unique_ptr<server::GraspdServer> server_;
  std::string address_;
  std::unique_ptr<client::GraspdClient> client_;
};

TEST_F(ClientServerTest, HealthServingThenNotServingOnShutdown) {
  client::ServingStatus status = client::ServingStatus::kUnknown;
  ASSERT_TRUE(client_->Health(&status).ok());
  EXPECT_EQ(status, client::ServingStatus::kServing);
  ASSERT_TRUE(client_->Health(&status, {}, "graspd.v1.GraspPlanningService").ok());
  EXPECT_EQ(status, client::ServingStatus::kServing);
  server_->BeginShutdown();
  ASSERT_TRUE(client_->Health(&status).ok());
  EXPECT_EQ(status, client::ServingStatus::kNotServing);
}

TEST_F(ClientServerTest, PlanOnTheExampleFindsItsObjects) {
  graspd::v1::PlanGraspsResponse response;
  client::CallOptions call;
  call.request_id = "client-test-42";
  const grpc::Status status = client_->PlanGrasps(ExampleRequest(), &response, call);
  ASSERT_TRUE(status.ok()) << client::FormatStatus(status);
  EXPECT_EQ(response.request_id(), "client-test-42");
  EXPECT_EQ(response.frame_id(), "camera");
  EXPECT_TRUE(response.has_support_plane());
  EXPECT_GT(response.stage_timings_size(), 0);
  // Every synthetic object is found: its centroid within 1.5 cm of the centroid
  // of the points the camera saw of it (the planner only sees the near side).
  auto scene = SyntheticTabletopScene::Create();
  ASSERT_TRUE(scene.ok());
  const auto& truth = scene->truth().objects;
  ASSERT_EQ(response.objects_size(), static_cast<int>(truth.size()));
  std::vector<Eigen::Vector3d> seen(truth.size(), Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < scene->cloud().size(); ++i) {
    const int label = scene->pixel_labels()[i];
    if (label >= 0) seen[label] += scene->cloud().points[i].cast<double>();
  }
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const Eigen::Vector3d expected = seen[k] / static_cast<double>(truth[k].visible_points);
    double best = 1e9;
    for (const auto& o : response.objects()) {
      const Eigen::Vector3d c(o.centroid().x(), o.centroid().y(), o.centroid().z());
      best = std::min(best, (c - expected).norm());
    }
    EXPECT_LT(best, 0.015) << truth[k].label;
  }
  EXPECT_GE(response.grasps_size(), 1);
}

TEST_F(ClientServerTest, RpcErrorsKeepTheirCode) {
  graspd::v1::PlanGraspsRequest empty;  // no scene at all
  graspd::v1::PlanGraspsResponse response;
  EXPECT_EQ(client_->PlanGrasps(empty, &response).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  graspd::v1::PlanGraspsRequest unknown;
  unknown.set_scene_name("never_uploaded");
  EXPECT_EQ(client_->PlanGrasps(unknown, &response).error_code(), grpc::StatusCode::NOT_FOUND);
  client::CallOptions tiny;
  tiny.deadline = std::chrono::milliseconds(1);
  EXPECT_EQ(client_->PlanGrasps(ExampleRequest(), &response, tiny).error_code(),
            grpc::StatusCode::DEADLINE_EXCEEDED);
}

TEST_F(ClientServerTest, GraspctlDeleteSceneRemovesTheUploadedScene) {
  const std::string pcd =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
      "POINTS 2\nDATA ascii\n0 0 1\n1 0 1\n";
  graspd::v1::UploadSceneResponse uploaded;
  ASSERT_TRUE(
      client_->UploadScene("to_delete", pcd, graspd::v1::CLOUD_FILE_FORMAT_PCD, {}, &uploaded)
          .ok());
  std::string out, err;
  EXPECT_EQ(
      graspctl::testing::RunWords({"--server", address_, "delete-scene", "to_delete"}, &out, &err),
      graspctl::kExitOk)
      << err;
  EXPECT_EQ(out, "deleted to_delete (24 bytes freed)\n");
  EXPECT_EQ(server_->scenes().scene_count(), 0u);
  EXPECT_EQ(
      graspctl::testing::RunWords({"--server", address_, "delete-scene", "to_delete"}, &out, &err),
      graspctl::kExitRpcError);
  EXPECT_NE(err.find("NOT_FOUND"), std::string::npos) << err;
}

TEST_F(ClientServerTest, UploadChunksWithProgressThenPlanByName) {
  auto scene = SyntheticTabletopScene::Create();
  ASSERT_TRUE(scene.ok());
  const std::string pcd = WritePcd(scene->cloud(), PcdEncoding::kBinary);  // ~4.9 MB
  std::vector<std::uint64_t> progress;
  graspd::v1::UploadSceneResponse uploaded;
  const grpc::Status status = client_->UploadScene(
      "synthetic_1", pcd, graspd::v1::CLOUD_FILE_FORMAT_PCD,
      [&](std::uint64_t done, std::uint64_t total) {
        EXPECT_EQ(total, pcd.size());
        progress.push_back(done);
      },
      &uploaded);
  ASSERT_TRUE(status.ok()) << client::FormatStatus(status);
  EXPECT_EQ(uploaded.scene_name(), "synthetic_1");
  EXPECT_EQ(uploaded.size_bytes(), pcd.size());
  const std::size_t chunks = (pcd.size() + client::GraspdClient::kUploadChunkBytes - 1) /
                             client::GraspdClient::kUploadChunkBytes;
  ASSERT_EQ(progress.size(), chunks);
  EXPECT_EQ(progress.front(), client::GraspdClient::kUploadChunkBytes);
  EXPECT_EQ(progress.back(), pcd.size());

  graspd::v1::PlanGraspsRequest by_name;
  by_name.set_scene_name("synthetic_1");
  graspd::v1::PlanGraspsResponse response;
  ASSERT_TRUE(client_->PlanGrasps(by_name, &response).ok());
  EXPECT_EQ(response.objects_size(), static_cast<int>(scene->truth().objects.size()));
}

TEST_F(ClientServerTest, GraspctlHealthAndPlanJson) {
  std::ostringstream out, err;
  EXPECT_EQ(graspctl::RunGraspctl(Args(graspctl::Command::kHealth), out, err), 0) << err.str();
  EXPECT_EQ(out.str(), "SERVING\n");

  const auto path = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  graspctl::GraspctlArgs plan = Args(graspctl::Command::kPlan);
  plan.plan.scene.cloud_path = path.string();
  plan.plan.json = true;
  std::ostringstream json, plan_err;
  ASSERT_EQ(graspctl::RunGraspctl(plan, json, plan_err), 0) << plan_err.str();
  const nlohmann::json j = nlohmann::json::parse(json.str());
  EXPECT_GE(j["objects"].size(), 1u);
  EXPECT_GE(j["grasps"].size(), 1u);
  EXPECT_TRUE(j.contains("support_plane"));
  EXPECT_TRUE(j.contains("stage_timings"));
  EXPECT_TRUE(j.contains("total_ms"));
}

TEST_F(ClientServerTest, GraspctlPrintsTheCodeNameAndExitsNonZero) {
  graspctl::GraspctlArgs plan = Args(graspctl::Command::kPlan);
  plan.plan.scene.scene_name = "missing_scene";
  std::ostringstream out, err;
  EXPECT_EQ(graspctl::RunGraspctl(plan, out, err), graspctl::kExitRpcError);
  EXPECT_EQ(err.str().rfind("error: NOT_FOUND: ", 0), 0u) << err.str();

  graspctl::GraspctlArgs unreachable = Args(graspctl::Command::kHealth);
  unreachable.server = "127.0.0.1:1";
  unreachable.health_deadline_ms = 2000;
  std::ostringstream out2, err2;
  EXPECT_NE(graspctl::RunGraspctl(unreachable, out2, err2), 0);
  EXPECT_EQ(err2.str().rfind("error: UNAVAILABLE: ", 0), 0u) << err2.str();
}

TEST_F(ClientServerTest, BenchCountsEveryCall) {
  graspctl::GraspctlArgs bench = Args(graspctl::Command::kBench);
  bench.bench.plan.scene.example = true;
  bench.bench.clients = 2;
  bench.bench.duration_s = 1.0;
  bench.bench.json = true;
  std::ostringstream out, err;
  EXPECT_EQ(graspctl::RunGraspctl(bench, out, err), 0) << err.str() << out.str();
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_GE(j["calls"].get<int>(), 2);
  EXPECT_EQ(j["status_counts"]["OK"], j["calls"]);
  EXPECT_GT(j["throughput_per_s"].get<double>(), 0.0);
  EXPECT_LE(j["latency_ms"]["p50"].get<double>(), j["latency_ms"]["p99"].get<double>());
}

}  // namespace
}  // namespace graspd

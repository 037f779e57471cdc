// PlanGrasps over a real loopback server: happy paths on real data, request
// ids, and the error codes the API promises.
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include <gtest/gtest.h>

#include "tests/server/test_server.h"
#include "tests/support/test_data.h"

namespace graspd::server::testing {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class PlanGraspsServiceTest : public ::testing::Test {
 protected:
  // Also records the call's wall time seen by the client in last_call_ms_.
  grpc::Status Plan(const v1::PlanGraspsRequest& request, v1::PlanGraspsResponse* response) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    const auto start = std::chrono::steady_clock::now();
    grpc::Status status = server_.stub().PlanGrasps(&context, request, response);
    last_call_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return status;
  }
  static std::string TableMug() {
    return graspd::testing::ReadFileBytes(graspd::testing::DataPath("clouds/gpd/table_mug.pcd"));
  }
  // A tiny valid request for the validation tests (the scene is never decoded).
  static v1::PlanGraspsRequest SmallRequest() {
    v1::PlanGraspsRequest request;
    request.mutable_cloud_file()->set_data("VERSION 0.7\n");
    return request;
  }
  TestServer server_;
  double last_call_ms_ = 0.0;
};

// `call_ms`: the wall time the client measured around the call.
void ExpectPlannedMugScene(const v1::PlanGraspsResponse& response, double call_ms) {
  EXPECT_EQ(response.frame_id(), "camera");
  EXPECT_EQ(response.planner(), v1::PLANNER_BOX);
  EXPECT_GT(response.input_points(), 10000u);
  ASSERT_GE(response.objects_size(), 1);
  ASSERT_GE(response.grasps_size(), 1) << response.reason();
  ASSERT_TRUE(response.has_support_plane());
  const v1::Vector3& n = response.support_plane().normal();
  EXPECT_NEAR(std::sqrt(n.x() * n.x() + n.y() * n.y() + n.z() * n.z()), 1.0, 1e-6);
  EXPECT_GT(response.support_plane().inlier_count(), 1000u);
  const v1::Grasp& best = response.grasps(0);
  EXPECT_EQ(best.frame_id(), "camera");
  EXPECT_GT(best.opening_m(), 0.0);
  EXPECT_NE(best.approach(), v1::APPROACH_KIND_UNSPECIFIED);
  const v1::Quaternion& q = best.pose().orientation();
  EXPECT_NEAR(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w(), 1.0, 1e-6);
  EXPECT_EQ(response.objects(0).collision_box().frame_id(), "camera");
  // Every stage of pipeline A ran and took time; the stages follow one another
  // inside the call, so they add up to no more than the server's total, which
  // is no more than the client's wall time around the call.
  std::set<std::string> stages;
  double stage_sum_ms = 0.0;
  for (const v1::StageTiming& t : response.stage_timings()) {
    stages.insert(t.stage());
    EXPECT_GT(t.ms(), 0.0) << t.stage();
    stage_sum_ms += t.ms();
  }
  for (const char* stage :
       {"queue_wait", "decode", "crop", "downsample", "plane", "cluster", "boxes", "grasps"}) {
    EXPECT_TRUE(stages.contains(stage)) << stage;
  }
  EXPECT_EQ(stages.size(), static_cast<std::size_t>(response.stage_timings_size()))
      << "a stage reported twice";
  EXPECT_GT(response.total_ms(), 0.0);
  EXPECT_LE(stage_sum_ms, response.total_ms());
  EXPECT_LE(response.total_ms(), call_ms);
  EXPECT_FALSE(response.request_id().empty());
}

TEST_F(PlanGraspsServiceTest, PlansOnPcdBytes) {
  const auto path = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  v1::PlanGraspsResponse response;
  grpc::Status status = Plan(CloudFileRequest(TableMug()), &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ExpectPlannedMugScene(response, last_call_ms_);
}

TEST_F(PlanGraspsServiceTest, PlansOnPackedCloudWithSameAnswer) {
  const auto path = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  v1::PlanGraspsRequest packed = PackedCloudRequest(TableMug());
  ASSERT_TRUE(packed.has_cloud());
  v1::PlanGraspsResponse from_packed, from_file;
  grpc::Status status = Plan(packed, &from_packed);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ExpectPlannedMugScene(from_packed, last_call_ms_);
  ASSERT_TRUE(Plan(CloudFileRequest(TableMug()), &from_file).ok());
  // Same points, same planner: the same objects and grasps.
  ASSERT_EQ(from_packed.objects_size(), from_file.objects_size());
  ASSERT_EQ(from_packed.grasps_size(), from_file.grasps_size());
  EXPECT_NEAR(from_packed.grasps(0).pose().position().x(),
              from_file.grasps(0).pose().position().x(), 1e-6);
}

TEST_F(PlanGraspsServiceTest, EchoesCallerRequestIdInResponseTrailerAndLog) {
  const auto path = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  grpc::ClientContext context;
  context.AddMetadata("x-request-id", "test-req-42");
  v1::PlanGraspsResponse response;
  ASSERT_TRUE(server_.stub().PlanGrasps(&context, CloudFileRequest(TableMug()), &response).ok());
  EXPECT_EQ(response.request_id(), "test-req-42");
  auto trailer = context.GetServerTrailingMetadata().find("x-request-id");
  ASSERT_NE(trailer, context.GetServerTrailingMetadata().end());
  EXPECT_EQ(std::string(trailer->second.data(), trailer->second.size()), "test-req-42");
  const std::string log = server_.log_text();
  EXPECT_NE(log.find("method=/graspd.v1.GraspPlanningService/PlanGrasps request_id=test-req-42 "
                     "code=OK duration_ms="),
            std::string::npos)
      << log;
}

TEST_F(PlanGraspsServiceTest, GeneratesRequestIdWhenAbsent) {
  v1::PlanGraspsRequest request = SmallRequest();
  request.set_planner(static_cast<v1::Planner>(99));
  grpc::ClientContext context;
  v1::PlanGraspsResponse response;
  EXPECT_FALSE(server_.stub().PlanGrasps(&context, request, &response).ok());
  auto trailer = context.GetServerTrailingMetadata().find("x-request-id");
  ASSERT_NE(trailer, context.GetServerTrailingMetadata().end());
  EXPECT_EQ(trailer->second.size(), 16u);
}

struct InvalidCase {
  const char* name;
  void (*mutate)(v1::PlanGraspsRequest&);
  grpc::StatusCode code;
  const char* message_prefix;  // the field, then ": "
};

class PlanGraspsInvalidTest : public PlanGraspsServiceTest,
                              public ::testing::WithParamInterface<InvalidCase> {};

TEST_P(PlanGraspsInvalidTest, AnswersWithTheCodeAndNamesTheField) {
  v1::PlanGraspsRequest request = SmallRequest();
  GetParam().mutate(request);
  v1::PlanGraspsResponse response;
  grpc::Status status = Plan(request, &response);
  EXPECT_EQ(status.error_code(), GetParam().code) << status.error_message();
  EXPECT_EQ(status.error_message().rfind(GetParam().message_prefix, 0), 0u)
      << status.error_message();
  // The server is still there and healthy.
  EXPECT_EQ(CheckHealth(server_.channel(), ""), 1);
}

void SetPackedXyz(v1::PlanGraspsRequest& r, std::uint32_t width, std::size_t data_bytes) {
  v1::PackedPointCloud& c = *r.mutable_cloud();
  c.set_width(width);
  c.set_height(1);
  c.set_point_step_bytes(12);
  const char* names[] = {"x", "y", "z"};
  for (std::uint32_t i = 0; i < 3; ++i) {
    v1::PointField& f = *c.add_fields();
    f.set_name(names[i]);
    f.set_offset_bytes(4 * i);
    f.set_type(v1::POINT_FIELD_TYPE_FLOAT32);
    f.set_count(1);
  }
  c.set_data(std::string(data_bytes, '\0'));
}

const InvalidCase kInvalidCases[] = {
    {"NoScene", [](v1::PlanGraspsRequest& r) { r.clear_scene(); },
     grpc::StatusCode::INVALID_ARGUMENT,
     "scene: one of cloud, cloud_file, rgbd, scene_name is required"},
    {"EmptyCloud", [](v1::PlanGraspsRequest& r) { SetPackedXyz(r, 0, 0); },
     grpc::StatusCode::INVALID_ARGUMENT, "cloud: empty cloud"},
    {"StrideTimesCountNotDataSize", [](v1::PlanGraspsRequest& r) { SetPackedXyz(r, 100, 1000); },
     grpc::StatusCode::INVALID_ARGUMENT, "cloud.data: "},
    {"EmptyCloudFile", [](v1::PlanGraspsRequest& r) { r.mutable_cloud_file()->clear_data(); },
     grpc::StatusCode::INVALID_ARGUMENT, "cloud_file.data: "},
    {"NanSensorOrigin", [](v1::PlanGraspsRequest& r) { r.mutable_sensor_origin()->set_y(kNaN); },
     grpc::StatusCode::INVALID_ARGUMENT, "sensor_origin.y: must be finite"},
    {"InfGravity",
     [](v1::PlanGraspsRequest& r) {
       r.mutable_gravity()->set_z(std::numeric_limits<double>::infinity());
     },
     grpc::StatusCode::INVALID_ARGUMENT, "gravity.z: must be finite"},
    {"NanWorkspace",
     [](v1::PlanGraspsRequest& r) { r.mutable_workspace()->mutable_min_m()->set_x(kNaN); },
     grpc::StatusCode::INVALID_ARGUMENT, "workspace.min_m.x: must be finite"},
    {"WorkspaceMinAboveMax",
     [](v1::PlanGraspsRequest& r) {
       r.mutable_workspace()->mutable_min_m()->set_z(2.0);
       r.mutable_workspace()->mutable_max_m()->set_z(1.0);
     },
     grpc::StatusCode::INVALID_ARGUMENT, "workspace.min_m.z: greater than max_m.z"},
    {"UnknownPlanner",
     [](v1::PlanGraspsRequest& r) { r.set_planner(static_cast<v1::Planner>(99)); },
     grpc::StatusCode::INVALID_ARGUMENT, "planner: unknown value 99"},
    {"NegativeGripperOpening",
     [](v1::PlanGraspsRequest& r) { r.mutable_gripper()->set_max_opening_m(-0.05); },
     grpc::StatusCode::INVALID_ARGUMENT, "gripper.max_opening_m: must be positive"},
    {"NanGripperOpening",
     [](v1::PlanGraspsRequest& r) { r.mutable_gripper()->set_max_opening_m(kNaN); },
     grpc::StatusCode::INVALID_ARGUMENT, "gripper.max_opening_m: "},
    {"NegativeSegmentationVoxel",
     [](v1::PlanGraspsRequest& r) { r.mutable_segmentation()->set_voxel_size_m(-1); },
     grpc::StatusCode::INVALID_ARGUMENT, "segmentation.voxel_size_m: "},
    {"TargetClassOnACloud",
     [](v1::PlanGraspsRequest& r) { r.mutable_target()->set_class_name("cup"); },
     grpc::StatusCode::INVALID_ARGUMENT, "target.class_name: a class target needs an rgbd scene"},
    {"GenerativePlannerOnACloud",
     [](v1::PlanGraspsRequest& r) { r.set_planner(v1::PLANNER_GENERATIVE); },
     grpc::StatusCode::INVALID_ARGUMENT, "planner: PLANNER_GENERATIVE plans on depth images"},
    // Served (tests/server/multi_view_plan_service_test.cc), but only with the views' poses.
    {"MultiViewPlannerWithoutViewPoses",
     [](v1::PlanGraspsRequest& r) { r.set_planner(v1::PLANNER_MULTI_VIEW); },
     grpc::StatusCode::INVALID_ARGUMENT, "view_poses: PLANNER_MULTI_VIEW needs the poses"},
    {"UnknownSceneName", [](v1::PlanGraspsRequest& r) { r.set_scene_name("never-uploaded"); },
     grpc::StatusCode::NOT_FOUND, "scene_name: no uploaded scene named 'never-uploaded'"},
    {"CorruptPcd",
     [](v1::PlanGraspsRequest& r) {
       r.mutable_cloud_file()->set_data(
           "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4\n"
           "TYPE F F F\nCOUNT 1 1 1\nWIDTH 99999\nHEIGHT 1\n"
           "POINTS 99999\nDATA binary\n\x01\x02\x03");
     },
     grpc::StatusCode::INVALID_ARGUMENT, "cloud_file.data"},
    {"CorruptPly",
     [](v1::PlanGraspsRequest& r) {
       r.mutable_cloud_file()->set_format(v1::CLOUD_FILE_FORMAT_PLY);
       r.mutable_cloud_file()->set_data(
           "ply\nformat binary_little_endian 1.0\n"
           "element vertex 1000000\nproperty float x\nend_header\n");
     },
     grpc::StatusCode::INVALID_ARGUMENT, "cloud_file.data"},
};

INSTANTIATE_TEST_SUITE_P(Requests, PlanGraspsInvalidTest, ::testing::ValuesIn(kInvalidCases),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST_F(PlanGraspsServiceTest, UnknownTargetObjectIsOkWithoutGraspsAndWithReason) {
  const auto path = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  v1::PlanGraspsRequest request = CloudFileRequest(TableMug());
  request.mutable_target()->set_object_id(9999);
  v1::PlanGraspsResponse response;
  grpc::Status status = Plan(request, &response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(response.grasps_size(), 0);
  EXPECT_FALSE(response.reason().empty());
}

TEST_F(PlanGraspsServiceTest, WorkspaceInAnotherFrameIsRejected) {
  const auto path = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  v1::PlanGraspsRequest request = CloudFileRequest(TableMug());
  request.mutable_workspace()->set_frame_id("base_link");
  request.mutable_workspace()->mutable_max_m()->set_z(5);
  v1::PlanGraspsResponse response;
  grpc::Status status = Plan(request, &response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(status.error_message().rfind("workspace.frame_id: ", 0), 0u) << status.error_message();
}

}  // namespace
}  // namespace graspd::server::testing

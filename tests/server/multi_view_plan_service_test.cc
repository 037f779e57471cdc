// PlanGrasps with PLANNER_MULTI_VIEW over a real loopback server: the real
// instant-ngp fox phone capture, fused into one cloud by structure from motion
// (every other frame), uploaded with UploadScene and planned by name with the
// frames' camera poses as view_poses: one object with its box, the ground,
// grasps on the object and none below the ground. Bad input (one view, no
// view poses, an RGB-D frame, an organized cloud, a target, options the
// planner does not use) is INVALID_ARGUMENT naming the field; an unknown
// scene is NOT_FOUND.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/capture/multi_view_planner.h"
#include "core/capture/sfm/sparse_reconstruction.h"
#include "core/io/cloud_file.h"
#include "proto/convert/pose_conversion.h"
#include "tests/server/test_server.h"
#include "tests/support/phone_capture.h"
#include "tests/support/test_data.h"

namespace graspd::server::testing {
namespace {

constexpr std::size_t kChunk = 1 << 20;
constexpr std::size_t kFoxFrameStride = 2;  // as capture_pipeline_fox_test

// The fox capture fused into one cloud (W, metres) and the poses of the frames
// it was fused from; loaded and reconstructed once per process.
struct FusedFox {
  std::string error;  // why there is none, when there is none
  PointCloud cloud_W;
  std::vector<Pose> X_WC;
};

const FusedFox& LoadFusedFox() {
  static const FusedFox fox = [] {
    FusedFox out;
    const auto start = std::chrono::steady_clock::now();
    Result<graspd::testing::PhoneCapture> capture = graspd::testing::LoadFoxCapture();
    if (!capture.ok()) {
      out.error = capture.error().ToString();
      return out;
    }
    std::vector<CaptureFrame> frames;
    for (std::size_t i = 0; i < capture->frames.size(); i += kFoxFrameStride) {
      frames.push_back(capture->frames[i]);
      out.X_WC.push_back(capture->frames[i].X_WC);
    }
    Result<SparseReconstruction> sparse = ReconstructSparse(frames, capture->camera);
    if (!sparse.ok()) {
      out.error = sparse.error().ToString();
      return out;
    }
    out.cloud_W = std::move(sparse->points_W);
    out.cloud_W.frame_id = "fox";
    std::printf("fused fox: %zu frames, %zu points in %.0f ms\n", frames.size(), out.cloud_W.size(),
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count());
    return out;
  }();
  return fox;
}

bool InsideGrown(const OrientedBox& box, const Eigen::Vector3d& p_W, double grow) {
  const Eigen::Vector3d p_B = box.X_FB.inverse() * p_W;
  return (p_B.cwiseAbs() - 0.5 * box.size_m).maxCoeff() <= grow;
}

Eigen::Vector3d FromProto(const v1::Vector3& v) { return {v.x(), v.y(), v.z()}; }

OrientedBox FromProtoBox(const v1::OrientedBox& box) {
  OrientedBox out;
  Result<Pose> X_FB = FromProtoPose(box.pose(), "box");
  if (X_FB.ok()) out.X_FB = *X_FB;
  out.size_m = FromProto(box.size_m());
  return out;
}

class MultiViewPlanServiceTest : public ::testing::Test {
 protected:
  grpc::Status Plan(const v1::PlanGraspsRequest& request, v1::PlanGraspsResponse* response) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
    return server_.stub().PlanGrasps(&context, request, response);
  }

  // Uploads `cloud` as a binary PLY under `name`; the status of the upload.
  grpc::Status Upload(const std::string& name, const PointCloud& cloud) {
    const std::string ply = WritePly(cloud, PlyEncoding::kBinaryLittleEndian);
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    v1::UploadSceneResponse response;
    auto writer = server_.stub().UploadScene(&context, &response);
    v1::UploadSceneRequest message;
    v1::UploadSceneHeader& header = *message.mutable_header();
    header.set_scene_name(name);
    header.set_format(v1::CLOUD_FILE_FORMAT_PLY);
    header.set_total_size_bytes(ply.size());
    header.set_frame_id(cloud.frame_id);
    bool open = writer->Write(message);
    for (std::size_t at = 0; open && at < ply.size(); at += kChunk) {
      message.set_chunk(ply.substr(at, std::min(kChunk, ply.size() - at)));
      open = writer->Write(message);
    }
    writer->WritesDone();
    return writer->Finish();
  }

  // PLANNER_MULTI_VIEW on the uploaded scene `name` with these view poses.
  static v1::PlanGraspsRequest MultiViewRequest(const std::string& name,
                                                const std::vector<Pose>& X_WC) {
    v1::PlanGraspsRequest request;
    request.set_scene_name(name);
    request.set_planner(v1::PLANNER_MULTI_VIEW);
    for (const Pose& X : X_WC) ToProtoPose(X, *request.add_view_poses());
    return request;
  }

  TestServer server_;
};

#define REQUIRE_FUSED_FOX(fox)                                               \
  GRASPD_REQUIRE_DATA(graspd::testing::FoxCaptureDir() / "transforms.json"); \
  const FusedFox& fox = LoadFusedFox();                                      \
  ASSERT_TRUE(fox.error.empty()) << fox.error

TEST_F(MultiViewPlanServiceTest, FoxCaptureGivesGraspsOnTheObjectAboveTheGround) {
  REQUIRE_FUSED_FOX(fox);
  ASSERT_TRUE(Upload("fox_capture", fox.cloud_W).ok());
  v1::PlanGraspsResponse r;
  const grpc::Status status = Plan(MultiViewRequest("fox_capture", fox.X_WC), &r);
  ASSERT_TRUE(status.ok()) << status.error_message();

  EXPECT_EQ(r.planner(), v1::PLANNER_MULTI_VIEW);
  EXPECT_EQ(r.frame_id(), "fox");
  EXPECT_EQ(r.input_points(), fox.cloud_W.CountFinite());
  ASSERT_TRUE(r.has_support_plane());
  EXPECT_GT(r.support_plane().inlier_count(), 100u);
  const Eigen::Vector3d up = FromProto(r.support_plane().normal());
  const double d = r.support_plane().d_m();
  EXPECT_NEAR(up.norm(), 1.0, 1e-6);
  // The views look at the ground from its upper side (the normal is "up").
  Eigen::Vector3d cameras_W = Eigen::Vector3d::Zero();
  for (const Pose& X_WC : fox.X_WC) cameras_W += X_WC.translation();
  cameras_W /= static_cast<double>(fox.X_WC.size());
  EXPECT_GT(up.dot(cameras_W) + d, 0.1);

  ASSERT_EQ(r.objects_size(), 1);
  const v1::DetectedObject& object = r.objects(0);
  EXPECT_EQ(object.id(), 1u);
  EXPECT_EQ(object.segmentation(), "ground_object");
  EXPECT_GT(object.point_count(), 500u);
  EXPECT_LT(object.point_count(), r.input_points() / 2);  // the wall is not the object
  EXPECT_EQ(object.collision_box().frame_id(), "fox");
  const OrientedBox box = FromProtoBox(object.collision_box());
  // The fox (with its plaque) is a few decimetres across, not the whole room.
  EXPECT_GT(box.size_m.minCoeff(), 0.0);
  EXPECT_LT(box.size_m.maxCoeff(), 0.8);
  EXPECT_TRUE(InsideGrown(box, FromProto(object.centroid()), 0.0));

  ASSERT_GE(r.grasps_size(), 1) << r.reason();
  EXPECT_TRUE(r.reason().empty()) << r.reason();
  const Gripper gripper = TestConfig().default_gripper;
  for (const v1::Grasp& g : r.grasps()) {
    EXPECT_EQ(g.frame_id(), "fox");
    EXPECT_EQ(g.object_id(), 1u);
    EXPECT_GT(g.opening_m(), 0.0);
    Result<Pose> X_WG = FromProtoPose(g.pose(), "grasp");
    ASSERT_TRUE(X_WG.ok()) << X_WG.error().ToString();
    const Eigen::Vector3d p_W = X_WG->translation();
    EXPECT_TRUE(InsideGrown(box, p_W, 0.03)) << p_W.transpose();
    EXPECT_GT(up.dot(p_W) + d, 0.0) << p_W.transpose();  // above the ground
    Grasp grasp;
    grasp.X_FG = *X_WG;
    grasp.opening_m = g.opening_m();
    Plane ground;
    ground.normal = up;
    ground.d = d;
    EXPECT_FALSE(GripperReachesBelowPlane(grasp, gripper, ground)) << p_W.transpose();
  }
  for (std::size_t i = 1; i < static_cast<std::size_t>(r.grasps_size()); ++i) {
    EXPECT_GE(r.grasps(static_cast<int>(i) - 1).score(), r.grasps(static_cast<int>(i)).score());
  }
  std::printf(
      "fox multi-view: %u input points, object %u points, box %.2f x %.2f x %.2f m, "
      "%d grasps, total %.0f ms\n",
      r.input_points(), object.point_count(), box.size_m.x(), box.size_m.y(), box.size_m.z(),
      r.grasps_size(), r.total_ms());
  std::set<std::string> stages;
  for (const v1::StageTiming& t : r.stage_timings()) stages.insert(t.stage());
  for (const char* stage : {"queue_wait", "decode", "plane", "outliers", "object", "box", "render",
                            "inpaint", "plan"}) {
    EXPECT_TRUE(stages.contains(stage)) << stage;
  }
}

// The request's limits and workspace apply: max_grasps caps the answer, a
// workspace with nothing in it is OK with no grasps and says why.
TEST_F(MultiViewPlanServiceTest, MaxGraspsAndWorkspaceApply) {
  REQUIRE_FUSED_FOX(fox);
  ASSERT_TRUE(Upload("fox_capture", fox.cloud_W).ok());
  v1::PlanGraspsRequest capped = MultiViewRequest("fox_capture", fox.X_WC);
  capped.mutable_limits()->set_max_grasps(1);
  v1::PlanGraspsResponse one;
  const grpc::Status status = Plan(capped, &one);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(one.grasps_size(), 1) << one.reason();

  v1::PlanGraspsRequest far = MultiViewRequest("fox_capture", fox.X_WC);
  v1::AxisAlignedBox& workspace = *far.mutable_workspace();
  for (v1::Vector3* corner : {workspace.mutable_min_m(), workspace.mutable_max_m()}) {
    corner->set_x(100.0);
    corner->set_y(100.0);
    corner->set_z(100.0);
  }
  workspace.mutable_max_m()->set_x(101.0);
  v1::PlanGraspsResponse none;
  ASSERT_TRUE(Plan(far, &none).ok());
  EXPECT_EQ(none.grasps_size(), 0);
  EXPECT_EQ(none.objects_size(), 0);
  EXPECT_EQ(none.input_points(), 0u);
  EXPECT_EQ(none.reason(), "no finite point inside the workspace");
}

// Two camera poses that are not one view.
std::vector<Pose> TwoViews() {
  Pose a = Pose::Identity();
  Pose b = Pose::Identity();
  b.translation() = Eigen::Vector3d(0.3, 0.0, 0.0);
  b.linear() = Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return {a, b};
}

void ExpectStatus(const grpc::Status& status, grpc::StatusCode code, const std::string& prefix) {
  EXPECT_EQ(status.error_code(), code) << status.error_message();
  EXPECT_EQ(status.error_message().rfind(prefix, 0), 0u)
      << "'" << status.error_message() << "' does not start with '" << prefix << "'";
}

// A small unorganized cloud (never planned: every case fails before or at decoding).
const char kSmallPcd[] =
    "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4\nHEIGHT 1\n"
    "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n0 0 1\n0.1 0 1\n0 0.1 1\n0.1 0.1 1\n";
// The same points as one organized 2x2 sensor image.
const char kOrganizedPcd[] =
    "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 2\n"
    "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n0 0 1\n0.1 0 1\n0 0.1 1\n0.1 0.1 1\n";

v1::PlanGraspsRequest SmallMultiView(const std::vector<Pose>& X_WC) {
  v1::PlanGraspsRequest request = CloudFileRequest(kSmallPcd);
  request.set_planner(v1::PLANNER_MULTI_VIEW);
  for (const Pose& X : X_WC) ToProtoPose(X, *request.add_view_poses());
  return request;
}

TEST_F(MultiViewPlanServiceTest, OneViewOrNoViewPosesIsInvalidArgument) {
  v1::PlanGraspsResponse r;
  ExpectStatus(Plan(SmallMultiView({}), &r), grpc::StatusCode::INVALID_ARGUMENT,
               "view_poses: PLANNER_MULTI_VIEW needs the poses of the views");
  ExpectStatus(Plan(SmallMultiView({Pose::Identity()}), &r), grpc::StatusCode::INVALID_ARGUMENT,
               "view_poses: one pose is a single view");
  const Pose same = TwoViews()[1];
  ExpectStatus(Plan(SmallMultiView({same, same, same}), &r), grpc::StatusCode::INVALID_ARGUMENT,
               "view_poses: all 3 poses are one view");
  v1::PlanGraspsRequest bad_rotation = SmallMultiView(TwoViews());
  bad_rotation.mutable_view_poses(1)->mutable_orientation()->set_w(2.0);
  ExpectStatus(Plan(bad_rotation, &r), grpc::StatusCode::INVALID_ARGUMENT,
               "view_poses[1].orientation");
  v1::PlanGraspsRequest nan_position = SmallMultiView(TwoViews());
  nan_position.mutable_view_poses(0)->mutable_position()->set_y(
      std::numeric_limits<double>::quiet_NaN());
  ExpectStatus(Plan(nan_position, &r), grpc::StatusCode::INVALID_ARGUMENT,
               "view_poses[0].position");
}

TEST_F(MultiViewPlanServiceTest, SingleViewScenesAreInvalidArgument) {
  v1::PlanGraspsResponse r;
  v1::PlanGraspsRequest rgbd = SmallMultiView(TwoViews());
  rgbd.mutable_rgbd()->mutable_depth()->set_width_px(2);
  ExpectStatus(Plan(rgbd, &r), grpc::StatusCode::INVALID_ARGUMENT,
               "rgbd: one RGB-D frame is a single view");
  v1::PlanGraspsRequest organized = SmallMultiView(TwoViews());
  organized.mutable_cloud_file()->set_data(kOrganizedPcd);
  ExpectStatus(Plan(organized, &r), grpc::StatusCode::INVALID_ARGUMENT,
               "cloud_file: an organized cloud (2x2) is a single sensor view");
}

TEST_F(MultiViewPlanServiceTest, MissingOrUnknownSceneIsNamed) {
  v1::PlanGraspsResponse r;
  v1::PlanGraspsRequest none = SmallMultiView(TwoViews());
  none.clear_cloud_file();
  ExpectStatus(Plan(none, &r), grpc::StatusCode::INVALID_ARGUMENT, "scene: one of cloud");
  v1::PlanGraspsRequest unknown = SmallMultiView(TwoViews());
  unknown.set_scene_name("never-uploaded");
  ExpectStatus(Plan(unknown, &r), grpc::StatusCode::NOT_FOUND,
               "scene_name: no uploaded scene named 'never-uploaded'");
}

TEST_F(MultiViewPlanServiceTest, WhatTheMultiViewPlannerDoesNotUseIsInvalidArgument) {
  v1::PlanGraspsResponse r;
  v1::PlanGraspsRequest target = SmallMultiView(TwoViews());
  target.mutable_target()->set_object_id(1);
  ExpectStatus(Plan(target, &r), grpc::StatusCode::INVALID_ARGUMENT,
               "target: PLANNER_MULTI_VIEW plans on the one object");
  v1::PlanGraspsRequest voxel = SmallMultiView(TwoViews());
  voxel.mutable_segmentation()->set_voxel_size_m(0.01);
  ExpectStatus(Plan(voxel, &r), grpc::StatusCode::INVALID_ARGUMENT,
               "segmentation.voxel_size_m: not used by PLANNER_MULTI_VIEW");
  v1::PlanGraspsRequest negative_plane = SmallMultiView(TwoViews());
  negative_plane.mutable_segmentation()->set_plane_distance_m(-0.01);
  ExpectStatus(Plan(negative_plane, &r), grpc::StatusCode::INVALID_ARGUMENT,
               "segmentation.plane_distance_m: must be positive");
  // View poses belong to the multi-view planner only.
  v1::PlanGraspsRequest box = SmallMultiView(TwoViews());
  box.set_planner(v1::PLANNER_BOX);
  ExpectStatus(Plan(box, &r), grpc::StatusCode::INVALID_ARGUMENT,
               "view_poses: only PLANNER_MULTI_VIEW takes view poses (got 2)");
}

}  // namespace
}  // namespace graspd::server::testing

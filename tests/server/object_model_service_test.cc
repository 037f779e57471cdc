// BuildObjectModel over a real loopback server on the slambook2 sequence (5
// real RGB-D frames with camera-to-world poses), sent as labelled clouds (the
// "object" is the room, so the registration thresholds are room-scale): the
// model grows with each good view, a view with a corrupted pose is rejected, a
// different scene restarts it. RGB-D views are decoded, cut and segmented by
// the session; their errors are checked here.
#include <gtest/gtest.h>

#include "core/io/packed_cloud.h"
#include "proto/convert/packed_cloud_conversion.h"
#include "proto/convert/pose_conversion.h"
#include "server/conversion/scene_decoding.h"
#include "tests/server/rgbd_fixtures.h"
#include "tests/server/test_server.h"
#include "tests/support/test_data.h"

namespace graspd::server::testing {
namespace {

using graspd::testing::DataPath;

class ObjectModelServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    GRASPD_REQUIRE_DATA(DataPath("rgbd/slambook2_ch5/pose.txt"));
    GRASPD_REQUIRE_DATA(DataPath("rgbd/open3d/TUM_depth.png"));
  }
  static v1::BuildObjectModelRequest SetupMessage() {
    v1::BuildObjectModelRequest r;
    v1::BuildObjectModelSetup& s = *r.mutable_setup();
    v1::ImageBox& box = *s.mutable_target()->mutable_image_box();
    box.set_width_px(640);
    box.set_height_px(480);
    s.set_segmentation_method("none");
    s.set_world_frame_id("world");
    v1::ObjectModelOptions& o = *s.mutable_options();
    o.set_voxel_size_m(0.01);
    o.set_max_correspondence_m(0.03);
    o.set_max_fitness_m(0.015);
    o.set_max_translation_m(0.1);
    o.set_min_overlap(0.2);
    return r;
  }
  // The frame as the labelled cloud a client would send: every second pixel
  // nearer than 3 m (the room's far walls are noise at this range), camera frame.
  static v1::BuildObjectModelRequest View(const v1::RgbdFrame& frame, const Pose& X_WC) {
    v1::BuildObjectModelRequest r;
    Result<RgbdImages> images = DecodeRgbdFrame(frame, "view.rgbd");
    EXPECT_TRUE(images.ok());
    if (images.ok()) {
      const PointCloud organized = BackProjectRgbd(*images);
      std::vector<Eigen::Vector3f> near;
      for (std::uint32_t v = 0; v < organized.height; v += 2) {
        for (std::uint32_t u = 0; u < organized.width; u += 2) {
          const Eigen::Vector3f& p = organized.points[v * organized.width + u];
          if (IsFinite(p) && p.z() < 3.0f) near.push_back(p);
        }
      }
      ToProto(PackCloud(PointCloud::Unorganized(std::move(near), "camera")),
              *r.mutable_view()->mutable_cloud());
    }
    ToProtoPose(X_WC, *r.mutable_view()->mutable_camera_pose());
    return r;
  }
  static v1::BuildObjectModelRequest RgbdView(v1::RgbdFrame frame, const Pose& X_WC) {
    v1::BuildObjectModelRequest r;
    *r.mutable_view()->mutable_rgbd() = std::move(frame);
    ToProtoPose(X_WC, *r.mutable_view()->mutable_camera_pose());
    return r;
  }
  static ServerConfig RoomScale() {
    ServerConfig config = TestConfig();
    config.object_model.search_distance_m = 0.6;
    config.object_model.restart_overlap = 0.05;
    config.object_model.icp_iterations = 20;
    return config;
  }
  TestServer server_{RoomScale()};
};

TEST_F(ObjectModelServiceTest, GrowsRejectsACorruptedPoseAndRestartsOnASceneChange) {
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
  auto stream = server_.stub().BuildObjectModel(&context);
  ASSERT_TRUE(stream->Write(SetupMessage()));
  v1::BuildObjectModelResponse r;
  std::uint32_t last_points = 0;
  for (int i = 1; i <= 3; ++i) {
    ASSERT_TRUE(stream->Write(View(SlambookFrame(i), SlambookPose(i))));
    ASSERT_TRUE(stream->Read(&r));
    EXPECT_EQ(r.status(), i == 1 ? v1::VIEW_STATUS_INITIALIZED : v1::VIEW_STATUS_ACCEPTED)
        << "view " << i << ": " << r.reason();
    EXPECT_GT(r.model_points(), last_points) << "view " << i;
    EXPECT_EQ(r.views_in_model(), static_cast<std::uint32_t>(i));
    EXPECT_EQ(r.collision_box().frame_id(), "world");
    EXPECT_GT(r.collision_box().size_m().x(), 0.5);  // a room
    last_points = r.model_points();
  }
  // View 3 again with its camera pose off by 0.3 m (diagonally; along one axis
  // the view could slide along the walls): rejected, the model unchanged.
  Pose corrupted = SlambookPose(3);
  corrupted.translation() += Eigen::Vector3d(0.2, 0.1, 0.2);
  ASSERT_TRUE(stream->Write(View(SlambookFrame(3), corrupted)));
  ASSERT_TRUE(stream->Read(&r));
  EXPECT_EQ(r.status(), v1::VIEW_STATUS_REJECTED) << r.reason();
  EXPECT_FALSE(r.reason().empty());
  EXPECT_EQ(r.model_points(), last_points);
  // The next view with its true pose is accepted.
  ASSERT_TRUE(stream->Write(View(SlambookFrame(4), SlambookPose(4))));
  ASSERT_TRUE(stream->Read(&r));
  EXPECT_EQ(r.status(), v1::VIEW_STATUS_ACCEPTED) << r.reason();
  EXPECT_GE(r.model_points(), last_points);
  // A different scene where the model was: the TUM desk at view 4's pose.
  v1::RgbdFrame tum = TumFrame();
  ASSERT_TRUE(stream->Write(View(tum, Pose(Eigen::Translation3d(0, 0, 8.0)))));
  ASSERT_TRUE(stream->Read(&r));
  EXPECT_EQ(r.status(), v1::VIEW_STATUS_RESTARTED) << r.reason();
  EXPECT_EQ(r.views_in_model(), 1u);
  ASSERT_TRUE(stream->WritesDone());
  EXPECT_TRUE(stream->Finish().ok());
}

TEST_F(ObjectModelServiceTest, BadViewsEndTheStreamWithClearErrors) {
  const auto run = [&](std::vector<v1::BuildObjectModelRequest> messages) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    auto stream = server_.stub().BuildObjectModel(&context);
    for (const auto& m : messages) stream->Write(m);
    stream->WritesDone();
    v1::BuildObjectModelResponse r;
    while (stream->Read(&r)) {
    }
    return stream->Finish();
  };
  v1::BuildObjectModelRequest view = RgbdView(SlambookFrame(1), SlambookPose(1));
  grpc::Status s = run({view});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::FAILED_PRECONDITION) << s.error_message();
  v1::BuildObjectModelRequest nan_pose = view;
  nan_pose.mutable_view()->mutable_camera_pose()->mutable_position()->set_y(std::nan(""));
  s = run({SetupMessage(), nan_pose});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(s.error_message().find("view.camera_pose"), std::string::npos) << s.error_message();
  v1::BuildObjectModelRequest truncated = view;
  truncated.mutable_view()->mutable_rgbd()->mutable_depth()->mutable_data()->resize(1000);
  s = run({SetupMessage(), truncated});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(s.error_message().find("view.rgbd.depth"), std::string::npos) << s.error_message();
  v1::BuildObjectModelRequest by_class = SetupMessage();
  by_class.mutable_setup()->mutable_target()->set_class_name("cup");
  s = run({by_class});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::FAILED_PRECONDITION) << s.error_message();
  v1::BuildObjectModelRequest bad_method = SetupMessage();
  bad_method.mutable_setup()->set_segmentation_method("blob");
  s = run({bad_method});
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(s.error_message().find("setup.segmentation_method"), std::string::npos);
}

}  // namespace
}  // namespace graspd::server::testing

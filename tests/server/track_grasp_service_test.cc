// TrackGrasp over a real loopback server on a replayed TUM desk sequence:
// the real frame with fresh sensor-like depth noise per frame, a chair as the
// target, GR-ConvNet on a crop around it. The averaged
// grasp settles closer than single frames scatter; painting the chairs out of
// the colour image turns the state to LOST.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/server/rgbd_fixtures.h"
#include "tests/server/test_server.h"
#include "tests/support/test_data.h"

namespace graspd::server::testing {
namespace {

using graspd::testing::DataPath;

Eigen::Vector3d Position(const v1::Grasp& g) {
  return {g.pose().position().x(), g.pose().position().y(), g.pose().position().z()};
}

// The TUM frame as raw images: depth (1/5000 m units) with Gaussian noise of
// `sigma_m`, and the colour with the `erase` boxes painted grey.
v1::RgbdFrame NoisyTumFrame(std::mt19937& rng, double sigma_m, const std::vector<cv::Rect>& erase) {
  v1::RgbdFrame frame = TumFrame();
  const std::string& png = frame.depth().data();
  cv::Mat depth =
      cv::imdecode(cv::Mat(1, static_cast<int>(png.size()), CV_8UC1, const_cast<char*>(png.data())),
                   cv::IMREAD_UNCHANGED);
  std::normal_distribution<double> noise(0.0, sigma_m * 5000.0);
  for (auto it = depth.begin<std::uint16_t>(); it != depth.end<std::uint16_t>(); ++it) {
    if (*it != 0) *it = static_cast<std::uint16_t>(std::clamp(*it + noise(rng), 1.0, 65535.0));
  }
  v1::Image& d = *frame.mutable_depth();
  d.set_encoding(v1::IMAGE_ENCODING_DEPTH_U16);
  d.set_width_px(640);
  d.set_height_px(480);
  d.set_data(reinterpret_cast<const char*>(depth.data), depth.total() * 2);
  if (!erase.empty()) {
    const std::string& cpng = frame.color().data();
    cv::Mat bgr = cv::imdecode(
        cv::Mat(1, static_cast<int>(cpng.size()), CV_8UC1, const_cast<char*>(cpng.data())),
        cv::IMREAD_COLOR);
    for (const cv::Rect& r : erase) cv::rectangle(bgr, r, cv::Scalar(128, 128, 128), cv::FILLED);
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    v1::Image& c = *frame.mutable_color();
    c.set_encoding(v1::IMAGE_ENCODING_RGB8);
    c.set_width_px(640);
    c.set_height_px(480);
    c.set_data(reinterpret_cast<const char*>(rgb.data), rgb.total() * 3);
  }
  return frame;
}

class TrackGraspServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const std::string& f : DetectorFiles()) GRASPD_REQUIRE_DATA(std::filesystem::path(f));
    GRASPD_REQUIRE_DATA(DataPath("rgbd/open3d/TUM_depth.png"));
    GRASPD_REQUIRE_DATA(DataPath("models/grconvnet3_cornell_rgbd_ch16/model.onnx"));
    ServerConfig config = DetectorConfig();
    config.generative.model_dir = DataPath("models/grconvnet3_cornell_rgbd_ch16").string();
    config.generative.card_path =
        graspd::testing::SourcePath("models/grconvnet3_cornell_rgbd_ch16/model_card.yaml");
    config.generative.threads = 2;
    server_ = std::make_unique<TestServer>(config);
  }
  std::unique_ptr<TestServer> server_;
};

TEST_F(TrackGraspServiceTest, AveragedGraspIsSteadyAndLosingTheTargetTurnsLost) {
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
  // Every chair the detector sees, to paint them out later.
  std::vector<cv::Rect> chairs;
  {
    v1::PlanGraspsRequest plan;
    *plan.mutable_rgbd() = TumFrame();
    plan.set_planner(v1::PLANNER_GENERATIVE);
    plan.mutable_target()->set_class_name("chair");
    grpc::ClientContext plan_context;
    v1::PlanGraspsResponse planned;
    ASSERT_TRUE(server_->stub().PlanGrasps(&plan_context, plan, &planned).ok());
    for (const v1::Detection& d : planned.detections()) {
      const v1::ImageBox& b = d.image_box();
      if (d.label() == "chair") {
        chairs.push_back(
            cv::Rect(b.x_px() - 15, b.y_px() - 15, b.width_px() + 30, b.height_px() + 30) &
            cv::Rect(0, 0, 640, 480));
      }
    }
    ASSERT_GE(chairs.size(), 1u);
  }
  auto stream = server_->stub().TrackGrasp(&context);
  v1::TrackGraspRequest setup;
  setup.mutable_setup()->mutable_target()->set_class_name("chair");
  setup.mutable_setup()->set_world_frame_id("world");
  setup.mutable_setup()->set_crop_to_target(true);
  ASSERT_TRUE(stream->Write(setup));

  std::mt19937 rng(11);
  std::vector<Eigen::Vector3d> single, averaged;
  v1::TrackGraspResponse response;
  constexpr int kSeen = 12;
  for (int i = 0; i < kSeen; ++i) {
    v1::TrackGraspRequest frame;
    *frame.mutable_frame()->mutable_rgbd() = NoisyTumFrame(rng, 0.002, {});
    frame.mutable_frame()->set_time_s(0.1 * i);
    frame.mutable_frame()->mutable_camera_pose()->mutable_orientation()->set_w(1.0);
    ASSERT_TRUE(stream->Write(frame));
    ASSERT_TRUE(stream->Read(&response));
    EXPECT_EQ(response.frame_index(), static_cast<std::uint32_t>(i));
    ASSERT_TRUE(response.has_target_box()) << response.reason();
    ASSERT_TRUE(response.has_frame_grasp()) << response.reason();
    single.push_back(Position(response.frame_grasp()));
    ASSERT_TRUE(response.has_averaged_grasp());
    EXPECT_EQ(response.averaged_grasp().frame_id(), "world");
    averaged.push_back(Position(response.averaged_grasp()));
  }
  EXPECT_EQ(response.state(), v1::TRACK_STATE_TRACKING);
  EXPECT_EQ(response.window(), 10u);  // the desk is ~1 m away: the far window
  EXPECT_EQ(response.averaged_count(), 10u);
  // Steady: the last averages move less than single frames scatter.
  double single_spread = 0, averaged_step = 0;
  for (std::size_t i = 1; i < single.size(); ++i) {
    single_spread = std::max(single_spread, (single[i] - single[0]).norm());
  }
  for (std::size_t i = single.size() - 3; i < averaged.size(); ++i) {
    averaged_step = std::max(averaged_step, (averaged[i] - averaged[i - 1]).norm());
  }
  EXPECT_LT(averaged_step, 0.01);
  EXPECT_LE(averaged_step, single_spread + 1e-9);

  // The chairs leave the scene: painted out of the colour, the detector loses them.
  bool lost = false;
  for (int i = 0; i < 10 && !lost; ++i) {
    v1::TrackGraspRequest frame;
    *frame.mutable_frame()->mutable_rgbd() = NoisyTumFrame(rng, 0.002, chairs);
    frame.mutable_frame()->set_time_s(0.1 * (kSeen + i));
    ASSERT_TRUE(stream->Write(frame));
    ASSERT_TRUE(stream->Read(&response));
    EXPECT_FALSE(response.has_frame_grasp());
    lost = response.state() == v1::TRACK_STATE_LOST;
    if (lost) {
      EXPECT_LT(response.seen_in_window(), 5u);
      EXPECT_FALSE(response.has_averaged_grasp());
    }
  }
  EXPECT_TRUE(lost);
  ASSERT_TRUE(stream->WritesDone());
  EXPECT_TRUE(stream->Finish().ok());
}

TEST_F(TrackGraspServiceTest, BadSetUpAndFramesEndTheStreamWithClearErrors) {
  struct Case {
    const char* what;
    std::vector<v1::TrackGraspRequest> messages;
    grpc::StatusCode code;
    const char* field;
  };
  v1::TrackGraspRequest good_setup;
  good_setup.mutable_setup()->mutable_target()->set_class_name("bottle");
  v1::TrackGraspRequest box_setup;
  v1::ImageBox& box = *box_setup.mutable_setup()->mutable_target()->mutable_image_box();
  box.set_x_px(600);
  box.set_y_px(400);
  box.set_width_px(100);
  box.set_height_px(100);
  v1::TrackGraspRequest frame;
  *frame.mutable_frame()->mutable_rgbd() = TumFrame();
  v1::TrackGraspRequest nan_pose = frame;
  nan_pose.mutable_frame()->mutable_camera_pose()->mutable_position()->set_x(std::nan(""));
  v1::TrackGraspRequest unknown = good_setup;
  unknown.mutable_setup()->mutable_target()->set_class_name("unicorn");
  v1::TrackGraspRequest zero_depth = frame;
  zero_depth.mutable_frame()->mutable_rgbd()->mutable_depth()->set_encoding(
      v1::IMAGE_ENCODING_DEPTH_U16);
  zero_depth.mutable_frame()->mutable_rgbd()->mutable_depth()->set_width_px(640);
  zero_depth.mutable_frame()->mutable_rgbd()->mutable_depth()->set_height_px(480);
  zero_depth.mutable_frame()->mutable_rgbd()->mutable_depth()->set_data(
      std::string(640 * 480 * 2, '\0'));
  const std::vector<Case> cases = {
      {"frame before set-up", {frame}, grpc::StatusCode::FAILED_PRECONDITION, "setup"},
      {"unknown class", {unknown}, grpc::StatusCode::INVALID_ARGUMENT, "setup.target.class_name"},
      {"NaN camera pose",
       {good_setup, nan_pose},
       grpc::StatusCode::INVALID_ARGUMENT,
       "frame.camera_pose"},
      {"box outside the image",
       {box_setup, frame},
       grpc::StatusCode::INVALID_ARGUMENT,
       "image_box"},
      {"all-zero depth", {good_setup, zero_depth}, grpc::StatusCode::INVALID_ARGUMENT, "depth"},
  };
  for (const Case& c : cases) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    auto stream = server_->stub().TrackGrasp(&context);
    for (const auto& m : c.messages) stream->Write(m);
    stream->WritesDone();
    v1::TrackGraspResponse response;
    while (stream->Read(&response)) {
    }
    const grpc::Status status = stream->Finish();
    EXPECT_EQ(status.error_code(), c.code) << c.what << ": " << status.error_message();
    EXPECT_NE(status.error_message().find(c.field), std::string::npos)
        << c.what << ": " << status.error_message();
  }
}

}  // namespace
}  // namespace graspd::server::testing

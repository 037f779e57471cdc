// CaptureService.ReconstructCapture over a real loopback server: the fox
// phone capture and real clouds reconstruct into an object with grasps; bad
// or incomplete streams fail with the part they got wrong and keep nothing.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include <gtest/gtest.h>

#include "core/capture/files/capture_files.h"
#include "core/io/cloud_file.h"
#include "graspd/v1/capture_service.grpc.pb.h"
#include "server/capture/capture_service.h"
#include "tests/server/test_server.h"
#include "tests/support/phone_capture.h"
#include "tests/support/test_data.h"

namespace graspd::server::testing {
namespace {

constexpr std::size_t kChunk = 1 << 20;
// The end-to-end test sends all 50 fox frames: every second frame alone
// reconstructs only ~1200 object points (the test wants thousands).
constexpr std::size_t kFoxFrameStride = 1;

struct Frame {
  v1::CaptureFrameHeader header;  // image_size_bytes set from `image` unless already set
  std::string image;
};

struct Outcome {
  grpc::Status status;
  v1::ReconstructCaptureResponse response;
};

// Writes `messages` in order (stopping when the server ends the call) and finishes.
Outcome Send(v1::CaptureService::Stub& stub,
             const std::vector<v1::ReconstructCaptureRequest>& messages,
             std::chrono::milliseconds deadline = std::chrono::seconds(120)) {
  Outcome out;
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + deadline);
  auto writer = stub.ReconstructCapture(&context, &out.response);
  for (const v1::ReconstructCaptureRequest& m : messages) {
    if (!writer->Write(m)) break;
  }
  writer->WritesDone();
  out.status = writer->Finish();
  return out;
}

void AddChunks(const std::string& bytes, std::vector<v1::ReconstructCaptureRequest>& messages) {
  for (std::size_t at = 0; at < bytes.size(); at += kChunk) {
    messages.emplace_back().set_chunk(bytes.substr(at, std::min(kChunk, bytes.size() - at)));
  }
}

// The header (frame_count from `frames` unless set), then each frame and its chunks.
std::vector<v1::ReconstructCaptureRequest> FramesStream(v1::ReconstructCaptureHeader header,
                                                        const std::vector<Frame>& frames) {
  if (header.frame_count() == 0) header.set_frame_count(static_cast<std::uint32_t>(frames.size()));
  std::vector<v1::ReconstructCaptureRequest> messages(1);
  *messages[0].mutable_header() = header;
  for (const Frame& f : frames) {
    v1::CaptureFrameHeader& h = *messages.emplace_back().mutable_frame();
    h = f.header;
    if (h.image_size_bytes() == 0) h.set_image_size_bytes(f.image.size());
    AddChunks(f.image, messages);
  }
  return messages;
}

std::vector<v1::ReconstructCaptureRequest> CloudStream(v1::ReconstructCaptureHeader header,
                                                       const std::string& ply) {
  header.set_cloud_size_bytes(ply.size());
  std::vector<v1::ReconstructCaptureRequest> messages(1);
  *messages[0].mutable_header() = header;
  AddChunks(ply, messages);
  return messages;
}

v1::ReconstructCaptureHeader FoxHeader(const CaptureFileSet& files) {
  v1::ReconstructCaptureHeader header;
  header.set_frame_id("fox");
  v1::CameraIntrinsics& in = *header.mutable_camera()->mutable_intrinsics();
  const PinholeIntrinsics& k = files.camera.intrinsics;
  in.set_width_px(k.width_px);
  in.set_height_px(k.height_px);
  in.set_fx_px(k.fx_px);
  in.set_fy_px(k.fy_px);
  in.set_cx_px(k.cx_px);
  in.set_cy_px(k.cy_px);
  for (double d : files.camera.distortion) in.add_distortion(d);
  header.set_pose_convention(v1::POSE_CONVENTION_OPENGL);
  header.set_meters_per_unit(graspd::testing::kFoxMetersPerUnit);
  return header;
}

// Every `stride`-th frame of the capture.
std::vector<Frame> FoxFrames(const CaptureFileSet& files, std::size_t stride) {
  std::vector<Frame> frames;
  for (std::size_t i = 0; i < files.frames.size(); i += stride) {
    const CaptureFrameFile& f = files.frames[i];
    Frame& frame = frames.emplace_back();
    frame.header.set_index(static_cast<std::uint32_t>(frames.size() - 1));
    frame.header.set_name(f.name);
    for (double v : f.camera_to_world) frame.header.add_camera_to_world(v);
    frame.image = graspd::testing::ReadFileBytes(f.image_path);
  }
  return frames;
}

Eigen::Vector3d ToEigen(const v1::Vector3& v) { return {v.x(), v.y(), v.z()}; }

// True when `p` lies in the box grown by `margin_m` on every side.
bool InsideBox(const v1::OrientedBox& box, const Eigen::Vector3d& p, double margin_m) {
  const v1::Quaternion& q = box.pose().orientation();
  const Eigen::Quaterniond rotation(q.w(), q.x(), q.y(), q.z());
  const Eigen::Vector3d p_B =
      rotation.normalized().inverse() * (p - ToEigen(box.pose().position()));
  const Eigen::Vector3d half = ToEigen(box.size_m()) / 2;
  return (p_B.cwiseAbs().array() <= half.array() + margin_m).all();
}

double SignedDistance(const v1::Plane& plane, const Eigen::Vector3d& p) {
  return ToEigen(plane.normal()).dot(p) + plane.d_m();
}

// Grasps are on the object and none reaches below the ground.
void ExpectGraspsOnObject(const v1::ReconstructCaptureResponse& r) {
  ASSERT_TRUE(r.has_object_box());
  ASSERT_TRUE(r.has_ground_plane());
  for (const v1::Grasp& g : r.grasps()) {
    const Eigen::Vector3d p = ToEigen(g.pose().position());
    EXPECT_TRUE(InsideBox(r.object_box(), p, 0.01)) << p.transpose();
    EXPECT_GE(SignedDistance(r.ground_plane(), p), 0.0) << p.transpose();
    EXPECT_EQ(g.frame_id(), r.frame_id());
  }
  for (std::size_t i = 1; i < static_cast<std::size_t>(r.grasps_size()); ++i) {
    EXPECT_GE(r.grasps(static_cast<int>(i) - 1).score(), r.grasps(static_cast<int>(i)).score());
  }
}

double TimingMs(const v1::ReconstructCaptureResponse& r, const std::string& stage) {
  for (const v1::StageTiming& t : r.timings()) {
    if (t.stage() == stage) return t.ms();
  }
  return -1;
}

class CaptureServiceTest : public ::testing::Test {
 protected:
  static ServerConfig Config() {
    ServerConfig config = TestConfig();
    config.capture.max_frames = 60;
    return config;
  }
  void SetUp() override { stub_ = v1::CaptureService::NewStub(server_.channel()); }

  // A valid two-frame header for the bad-input cases (a small camera).
  static v1::ReconstructCaptureHeader SmallHeader(std::uint32_t frames) {
    v1::ReconstructCaptureHeader header;
    v1::CameraIntrinsics& in = *header.mutable_camera()->mutable_intrinsics();
    in.set_width_px(64);
    in.set_height_px(48);
    in.set_fx_px(60);
    in.set_fy_px(60);
    in.set_cx_px(32);
    in.set_cy_px(24);
    header.set_pose_convention(v1::POSE_CONVENTION_OPENCV);
    header.set_frame_count(frames);
    return header;
  }
  static Frame SmallFrame(const std::string& image, double x = 0) {
    Frame f;
    const double m[16] = {1, 0, 0, x, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    for (double v : m) f.header.add_camera_to_world(v);
    f.image = image;
    return f;
  }
  void ExpectStatus(const Outcome& out, grpc::StatusCode code, const std::string& names) {
    EXPECT_EQ(out.status.error_code(), code) << out.status.error_message();
    EXPECT_NE(out.status.error_message().find(names), std::string::npos)
        << out.status.error_message();
  }

  TestServer server_{Config()};
  std::unique_ptr<v1::CaptureService::Stub> stub_;
};

// The whole fox capture through gRPC: thousands of object points, a ground
// plane, grasps on the fox and none below the plane.
TEST_F(CaptureServiceTest, FoxCaptureGivesTheObjectThePlaneAndGrasps) {
  const std::filesystem::path dir = graspd::testing::FoxCaptureDir();
  GRASPD_REQUIRE_DATA(dir / "transforms.json");
  Result<CaptureFileSet> files = ReadTransformsJson((dir / "transforms.json").string());
  ASSERT_TRUE(files.ok()) << files.error().ToString();
  const std::vector<Frame> frames = FoxFrames(*files, kFoxFrameStride);
  Outcome out = Send(*stub_, FramesStream(FoxHeader(*files), frames));
  ASSERT_TRUE(out.status.ok()) << out.status.error_message();
  const v1::ReconstructCaptureResponse& r = out.response;
  EXPECT_EQ(r.frame_id(), "fox");
  EXPECT_GT(r.num_points(), 2000u);
  EXPECT_GE(r.num_sparse_points(), r.num_points());
  EXPECT_GT(r.frames_used(), frames.size() / 2);
  EXPECT_EQ(r.object_cloud().width(), r.num_points());
  EXPECT_EQ(r.object_cloud().data().size(),
            std::size_t{r.num_points()} * r.object_cloud().point_step_bytes());
  ASSERT_TRUE(r.has_ground_plane());
  EXPECT_NEAR(ToEigen(r.ground_plane().normal()).norm(), 1.0, 1e-6);
  EXPECT_GT(r.ground_plane().inlier_count(), 100u);
  ASSERT_GT(r.grasps_size(), 0) << r.reason();
  ExpectGraspsOnObject(r);
  EXPECT_EQ(r.views_size(), 9);
  EXPECT_GT(TimingMs(r, "server_total"), 0.0);
  EXPECT_GT(TimingMs(r, "decode_images"), 0.0);
  std::printf("fox: %zu frames, %u points, %d grasps, server_total %.0f ms\n", frames.size(),
              r.num_points(), r.grasps_size(), TimingMs(r, "server_total"));
}

// A deadline that passes while the capture is reconstructed stops the work
// between stages: DEADLINE_EXCEEDED, and the worker is free again.
TEST_F(CaptureServiceTest, DeadlineStopsTheReconstruction) {
  const std::filesystem::path dir = graspd::testing::FoxCaptureDir();
  GRASPD_REQUIRE_DATA(dir / "transforms.json");
  Result<CaptureFileSet> files = ReadTransformsJson((dir / "transforms.json").string());
  ASSERT_TRUE(files.ok()) << files.error().ToString();
  // The whole capture uploads over loopback in about a tenth of the deadline and takes
  // several times longer than it to reconstruct (2-3 s here, >1.5 s on a faster CI machine;
  // ten frames alone reconstructed inside 800 ms there).
  const std::vector<Frame> frames = FoxFrames(*files, kFoxFrameStride);
  Outcome out =
      Send(*stub_, FramesStream(FoxHeader(*files), frames), std::chrono::milliseconds(700));
  EXPECT_EQ(out.status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED)
      << out.status.error_message();
  EXPECT_TRUE(server_.server().pool().WaitIdle(std::chrono::seconds(30)));
}

// A real cloud (the GPD table + mug scene, camera frame) sent as a PLY cloud
// capture: the table is the ground, the mug the object.
TEST_F(CaptureServiceTest, PlyCloudCaptureFindsTheObjectOnTheTable) {
  const std::filesystem::path path = graspd::testing::DataPath("clouds/gpd/table_mug.pcd");
  GRASPD_REQUIRE_DATA(path);
  Result<PointCloud> cloud = ReadPcd(graspd::testing::ReadFileBytes(path));
  ASSERT_TRUE(cloud.ok()) << cloud.error().ToString();
  v1::ReconstructCaptureHeader header;
  header.set_frame_id("camera");
  Outcome out =
      Send(*stub_, CloudStream(header, WritePly(*cloud, PlyEncoding::kBinaryLittleEndian)));
  ASSERT_TRUE(out.status.ok()) << out.status.error_message();
  const v1::ReconstructCaptureResponse& r = out.response;
  EXPECT_GT(r.num_points(), 500u);
  EXPECT_LT(r.num_points(), cloud->CountFinite() / 2);  // the table is not the object
  ASSERT_GT(r.grasps_size(), 0) << r.reason();
  ExpectGraspsOnObject(r);
  // The camera looks down at the table: up points back towards the camera (-z in C).
  EXPECT_LT(r.ground_plane().normal().z(), 0.0);
}

// A blank wall: one plane, nothing standing on it — OK, no grasps, a reason.
TEST_F(CaptureServiceTest, BlankWallCloudIsOkWithoutGraspsAndSaysWhy) {
  std::vector<Eigen::Vector3f> wall;
  for (int i = 0; i < 120; ++i) {
    for (int j = 0; j < 120; ++j) wall.emplace_back(0.004f * i, 0.004f * j, 0.5f);
  }
  const std::string ply =
      WritePly(PointCloud::Unorganized(std::move(wall)), PlyEncoding::kBinaryLittleEndian);
  Outcome out = Send(*stub_, CloudStream(v1::ReconstructCaptureHeader(), ply));
  ASSERT_TRUE(out.status.ok()) << out.status.error_message();
  EXPECT_EQ(out.response.grasps_size(), 0);
  EXPECT_FALSE(out.response.reason().empty());
}

TEST_F(CaptureServiceTest, MissingHeaderIsInvalidArgument) {
  std::vector<v1::ReconstructCaptureRequest> messages =
      FramesStream(SmallHeader(1), {SmallFrame("x")});
  messages.erase(messages.begin());
  ExpectStatus(Send(*stub_, messages), grpc::StatusCode::INVALID_ARGUMENT, "header");
  ExpectStatus(Send(*stub_, {}), grpc::StatusCode::INVALID_ARGUMENT, "header");
}

TEST_F(CaptureServiceTest, RepeatedHeaderAndChunkBeforeFrameAreInvalidArgument) {
  std::vector<v1::ReconstructCaptureRequest> twice =
      FramesStream(SmallHeader(1), {SmallFrame("x")});
  twice.insert(twice.begin() + 1, twice.front());
  ExpectStatus(Send(*stub_, twice), grpc::StatusCode::INVALID_ARGUMENT, "header: sent twice");
  std::vector<v1::ReconstructCaptureRequest> early(2);
  *early[0].mutable_header() = SmallHeader(1);
  early[1].set_chunk("abc");
  ExpectStatus(Send(*stub_, early), grpc::StatusCode::INVALID_ARGUMENT, "before the first frame");
}

TEST_F(CaptureServiceTest, NonRigidOrNanPoseNamesTheFramesMatrix) {
  Frame scaled = SmallFrame("x");
  scaled.header.set_camera_to_world(0, 2.0);  // not a rotation
  ExpectStatus(Send(*stub_, FramesStream(SmallHeader(2), {SmallFrame("x"), scaled})),
               grpc::StatusCode::INVALID_ARGUMENT, "frames[1].camera_to_world");
  Frame nan = SmallFrame("x");
  nan.header.set_camera_to_world(3, std::numeric_limits<double>::quiet_NaN());
  ExpectStatus(Send(*stub_, FramesStream(SmallHeader(1), {nan})),
               grpc::StatusCode::INVALID_ARGUMENT, "frames[0].camera_to_world");
  Frame short_matrix = SmallFrame("x");
  short_matrix.header.mutable_camera_to_world()->RemoveLast();
  ExpectStatus(Send(*stub_, FramesStream(SmallHeader(1), {short_matrix})),
               grpc::StatusCode::INVALID_ARGUMENT, "frames[0].camera_to_world");
}

TEST_F(CaptureServiceTest, UndecodableImageNamesTheFramesImage) {
  const std::string garbage(3000, '\x5a');
  ExpectStatus(
      Send(*stub_, FramesStream(SmallHeader(2), {SmallFrame(garbage), SmallFrame(garbage, 0.1)})),
      grpc::StatusCode::INVALID_ARGUMENT, "frames[0].image");
}

TEST_F(CaptureServiceTest, ImageOfTheWrongSizeNamesTheFramesImage) {
  const std::filesystem::path jpeg = graspd::testing::FoxCaptureDir() / "images/0001.jpg";
  GRASPD_REQUIRE_DATA(jpeg);
  const std::string fox = graspd::testing::ReadFileBytes(jpeg);  // 1080x1920, the header says 64x48
  Outcome out = Send(*stub_, FramesStream(SmallHeader(2), {SmallFrame(fox), SmallFrame(fox, 0.1)}));
  ExpectStatus(out, grpc::StatusCode::INVALID_ARGUMENT, "frames[0].image");
  EXPECT_NE(out.status.error_message().find("1080x1920"), std::string::npos);
}

TEST_F(CaptureServiceTest, StreamEndingEarlyNamesWhatIsMissing) {
  std::vector<v1::ReconstructCaptureRequest> messages =
      FramesStream(SmallHeader(5), {SmallFrame("abc"), SmallFrame("def"), SmallFrame("ghi")});
  ExpectStatus(Send(*stub_, messages), grpc::StatusCode::INVALID_ARGUMENT,
               "frames: 3 of 5 arrived");
  // A frame whose image stops short.
  Frame cut = SmallFrame("abc");
  cut.header.set_image_size_bytes(10);
  ExpectStatus(Send(*stub_, FramesStream(SmallHeader(1), {cut})),
               grpc::StatusCode::INVALID_ARGUMENT, "frames[0].image: 3 of 10 bytes");
  // A cloud capture whose PLY stops short.
  std::vector<v1::ReconstructCaptureRequest> cloud =
      CloudStream(v1::ReconstructCaptureHeader(), std::string(100, 'p'));
  cloud[0].mutable_header()->set_cloud_size_bytes(200);
  ExpectStatus(Send(*stub_, cloud), grpc::StatusCode::INVALID_ARGUMENT, "cloud: 100 of 200");
  // The server still answers: nothing of those streams is left in the way.
  EXPECT_EQ(CheckHealth(server_.channel(), kCaptureServiceName), 1);
}

TEST_F(CaptureServiceTest, MoreBytesThanDeclaredIsInvalidArgument) {
  Frame over = SmallFrame("abcdef");
  over.header.set_image_size_bytes(4);
  ExpectStatus(Send(*stub_, FramesStream(SmallHeader(1), {over})),
               grpc::StatusCode::INVALID_ARGUMENT, "image_size_bytes = 4");
  ExpectStatus(Send(*stub_, FramesStream(SmallHeader(1), {SmallFrame("a"), SmallFrame("b")})),
               grpc::StatusCode::INVALID_ARGUMENT, "more frames than header.frame_count");
}

TEST_F(CaptureServiceTest, LimitsAreResourceExhaustedNamingTheLimit) {
  ExpectStatus(Send(*stub_, FramesStream(SmallHeader(61), {SmallFrame("a")})),
               grpc::StatusCode::RESOURCE_EXHAUSTED, "capture.max_frames");
  Frame huge = SmallFrame("a");
  huge.header.set_image_size_bytes(std::uint64_t{1} << 40);
  ExpectStatus(Send(*stub_, FramesStream(SmallHeader(1), {huge})),
               grpc::StatusCode::RESOURCE_EXHAUSTED, "capture.max_image_bytes");
  std::vector<v1::ReconstructCaptureRequest> cloud =
      CloudStream(v1::ReconstructCaptureHeader(), "x");
  cloud[0].mutable_header()->set_cloud_size_bytes(std::uint64_t{1} << 40);
  ExpectStatus(Send(*stub_, cloud), grpc::StatusCode::RESOURCE_EXHAUSTED,
               "capture.max_cloud_bytes");
}

TEST_F(CaptureServiceTest, TotalImageBytesAreLimited) {
  ServerConfig config = Config();
  config.capture.max_total_bytes = 10;
  TestServer small(config);
  auto stub = v1::CaptureService::NewStub(small.channel());
  ExpectStatus(
      Send(*stub, FramesStream(SmallHeader(2), {SmallFrame("abcdef"), SmallFrame("ghijkl")})),
      grpc::StatusCode::RESOURCE_EXHAUSTED, "capture.max_total_bytes");
}

TEST_F(CaptureServiceTest, MalformedHeadersNameTheirField) {
  v1::ReconstructCaptureHeader none = SmallHeader(0);
  ExpectStatus(Send(*stub_, FramesStream(none, {})), grpc::StatusCode::INVALID_ARGUMENT,
               "header.frame_count");
  v1::ReconstructCaptureHeader no_convention = SmallHeader(1);
  no_convention.set_pose_convention(v1::POSE_CONVENTION_UNSPECIFIED);
  ExpectStatus(Send(*stub_, FramesStream(no_convention, {SmallFrame("a")})),
               grpc::StatusCode::INVALID_ARGUMENT, "header.pose_convention");
  v1::ReconstructCaptureHeader no_focal = SmallHeader(1);
  no_focal.mutable_camera()->mutable_intrinsics()->set_fx_px(0);
  ExpectStatus(Send(*stub_, FramesStream(no_focal, {SmallFrame("a")})),
               grpc::StatusCode::INVALID_ARGUMENT, "header.camera.intrinsics.fx_px");
  v1::ReconstructCaptureHeader negative_scale = SmallHeader(1);
  negative_scale.set_meters_per_unit(-1);
  ExpectStatus(Send(*stub_, FramesStream(negative_scale, {SmallFrame("a")})),
               grpc::StatusCode::INVALID_ARGUMENT, "header.meters_per_unit");
  v1::ReconstructCaptureHeader bad_gripper = SmallHeader(1);
  bad_gripper.mutable_gripper()->set_max_opening_m(-0.1);
  ExpectStatus(Send(*stub_, FramesStream(bad_gripper, {SmallFrame("a")})),
               grpc::StatusCode::INVALID_ARGUMENT, "header.gripper.max_opening_m");
  // An empty PLY parses to nothing: the core names the cloud.
  v1::ReconstructCaptureHeader header;
  ExpectStatus(Send(*stub_, CloudStream(header, "ply\nformat ascii 1.0\nend_header\n")),
               grpc::StatusCode::INVALID_ARGUMENT, "cloud");
}

TEST_F(CaptureServiceTest, HealthReportsTheCaptureService) {
  EXPECT_EQ(CheckHealth(server_.channel(), kCaptureServiceName), 1);
}

}  // namespace
}  // namespace graspd::server::testing

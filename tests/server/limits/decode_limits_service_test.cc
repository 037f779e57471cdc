// limits.max_decoded_points / limits.max_decoded_pixels on a real graspd with
// the default config: a few hundred bytes whose header declares a huge cloud
// or image are refused RESOURCE_EXHAUSTED naming the limit, before anything is
// decoded (a plan by cloud file, by RGB-D images, an upload and a capture's
// camera alike), and the server carries on.
#include <string>

#include <gtest/gtest.h>

#include "graspd/v1/capture_service.grpc.pb.h"
#include "tests/server/test_server.h"

namespace graspd::server::testing {
namespace {

void AppendLittle32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

// 100 million declared points (1.2 GB of xyz once decompressed) in ~300 bytes.
std::string CompressedPcdBomb() {
  std::string pcd =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 100000000\n"
      "HEIGHT 1\nPOINTS 100000000\nDATA binary_compressed\n";
  AppendLittle32(pcd, 13'700'000);
  AppendLittle32(pcd, 1'200'000'000);
  pcd.append(128, '\0');
  return pcd;
}

// A PNG signature and IHDR declaring 8192 x 8192 16-bit grey pixels, no data.
std::string PngBomb() {
  std::string png("\x89PNG\r\n\x1a\n", 8);
  png.append(std::string("\0\0\0\x0d", 4)).append("IHDR");
  png.append(std::string("\0\0\x20\0\0\0\x20\0", 8));  // 8192, 8192 big-endian
  png.append(std::string("\x10\0\0\0\0", 5)).append(std::string(4, '\0'));
  return png;
}

grpc::Status Plan(TestServer& server, const v1::PlanGraspsRequest& request) {
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
  v1::PlanGraspsResponse response;
  return server.stub().PlanGrasps(&context, request, &response);
}

TEST(DecodeLimitsServiceTest, CloudFileDeclaringTooManyPointsIsResourceExhausted) {
  TestServer server;
  v1::PlanGraspsRequest request;
  request.mutable_cloud_file()->set_data(CompressedPcdBomb());
  request.mutable_cloud_file()->set_format(v1::CLOUD_FILE_FORMAT_PCD);
  const grpc::Status s = Plan(server, request);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
  EXPECT_EQ(s.error_message().rfind("limits.max_decoded_points: ", 0), 0u) << s.error_message();
  EXPECT_NE(s.error_message().find("100000000 points"), std::string::npos) << s.error_message();
  EXPECT_EQ(CheckHealth(server.channel(), ""), 1);
}

TEST(DecodeLimitsServiceTest, UploadDeclaringTooManyPointsIsResourceExhaustedAndLeavesNothing) {
  TestServer server;
  const std::string bomb = CompressedPcdBomb();
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
  v1::UploadSceneResponse response;
  auto writer = server.stub().UploadScene(&context, &response);
  v1::UploadSceneRequest message;
  message.mutable_header()->set_scene_name("bomb");
  message.mutable_header()->set_total_size_bytes(bomb.size());
  ASSERT_TRUE(writer->Write(message));
  message.set_chunk(bomb);
  writer->Write(message);
  writer->WritesDone();
  const grpc::Status s = writer->Finish();
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
  EXPECT_EQ(s.error_message().rfind("limits.max_decoded_points: ", 0), 0u) << s.error_message();
  EXPECT_EQ(server.server().scenes().scene_count(), 0u);
  EXPECT_EQ(server.server().scenes().used_bytes(), 0);
}

TEST(DecodeLimitsServiceTest, PngDeclaringTooManyPixelsIsResourceExhausted) {
  TestServer server;
  v1::PlanGraspsRequest request;
  v1::RgbdFrame& rgbd = *request.mutable_rgbd();
  rgbd.mutable_depth()->set_encoding(v1::IMAGE_ENCODING_PNG);
  rgbd.mutable_depth()->set_data(PngBomb());
  rgbd.mutable_depth()->set_depth_scale_m(0.001);
  rgbd.mutable_depth()->set_frame_id("camera");
  v1::CameraIntrinsics& k = *rgbd.mutable_intrinsics();
  k.set_width_px(8192);
  k.set_height_px(8192);
  k.set_fx_px(500);
  k.set_fy_px(500);
  k.set_cx_px(4096);
  k.set_cy_px(4096);
  const grpc::Status s = Plan(server, request);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
  EXPECT_EQ(s.error_message().rfind("limits.max_decoded_pixels: ", 0), 0u) << s.error_message();
  EXPECT_EQ(CheckHealth(server.channel(), ""), 1);
}

TEST(DecodeLimitsServiceTest, CaptureCameraOverThePixelLimitIsRefusedAtTheHeader) {
  TestServer server;
  auto stub = v1::CaptureService::NewStub(server.channel());
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
  v1::ReconstructCaptureResponse response;
  auto writer = stub->ReconstructCapture(&context, &response);
  v1::ReconstructCaptureRequest header;
  header.mutable_header()->set_frame_count(1);
  v1::CameraIntrinsics& k = *header.mutable_header()->mutable_camera()->mutable_intrinsics();
  k.set_width_px(8192);  // 2^26 pixels per frame, each decoded before reconstruction
  k.set_height_px(8192);
  k.set_fx_px(5000);
  k.set_fy_px(5000);
  k.set_cx_px(4096);
  k.set_cy_px(4096);
  writer->Write(header);
  writer->WritesDone();
  const grpc::Status s = writer->Finish();
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
  EXPECT_EQ(s.error_message().rfind("limits.max_decoded_pixels: ", 0), 0u) << s.error_message();
}

}  // namespace
}  // namespace graspd::server::testing

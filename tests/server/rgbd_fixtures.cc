#include "tests/server/rgbd_fixtures.h"

#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "tests/server/test_server.h"
#include "tests/support/test_data.h"

namespace graspd::server::testing {
namespace {

using graspd::testing::DataPath;
using graspd::testing::ReadFileBytes;

void SetIntrinsics(v1::CameraIntrinsics& k, double fx, double fy, double cx, double cy) {
  k.set_width_px(640);
  k.set_height_px(480);
  k.set_fx_px(fx);
  k.set_fy_px(fy);
  k.set_cx_px(cx);
  k.set_cy_px(cy);
}

}  // namespace

ServerConfig DetectorConfig() {
  ServerConfig config = TestConfig();
  const std::string dir = DataPath("detector/yolo-fastest-1.1").string();
  config.detector.model_path = dir + "/yolo-fastest-1.1-xl.weights";
  config.detector.config_path = dir + "/yolo-fastest-1.1-xl.cfg";
  config.detector.names_path = dir + "/coco.names";
  return config;
}

std::vector<std::string> DetectorFiles() {
  const ServerConfig c = DetectorConfig();
  return {c.detector.model_path, c.detector.config_path, c.detector.names_path};
}

v1::RgbdFrame TumFrame() {
  v1::RgbdFrame frame;
  v1::Image& depth = *frame.mutable_depth();
  depth.set_frame_id("camera");
  depth.set_encoding(v1::IMAGE_ENCODING_PNG);
  depth.set_depth_scale_m(1.0 / 5000.0);
  depth.set_data(ReadFileBytes(DataPath("rgbd/open3d/TUM_depth.png")));
  v1::Image& color = *frame.mutable_color();
  color.set_encoding(v1::IMAGE_ENCODING_PNG);
  color.set_data(ReadFileBytes(DataPath("rgbd/open3d/TUM_color.png")));
  SetIntrinsics(*frame.mutable_intrinsics(), 525.0, 525.0, 319.5, 239.5);
  return frame;
}

v1::RgbdFrame SlambookFrame(int i) {
  const std::string dir = DataPath("rgbd/slambook2_ch5").string();
  v1::RgbdFrame frame;
  const cv::Mat d = cv::imread(dir + "/depth/" + std::to_string(i) + ".pgm", cv::IMREAD_UNCHANGED);
  v1::Image& depth = *frame.mutable_depth();
  depth.set_frame_id("camera");
  depth.set_encoding(v1::IMAGE_ENCODING_DEPTH_U16);
  depth.set_depth_scale_m(0.001);
  if (d.type() == CV_16UC1) {
    depth.set_width_px(static_cast<std::uint32_t>(d.cols));
    depth.set_height_px(static_cast<std::uint32_t>(d.rows));
    depth.set_data(reinterpret_cast<const char*>(d.data), d.total() * 2);
  }
  v1::Image& color = *frame.mutable_color();
  color.set_encoding(v1::IMAGE_ENCODING_PNG);
  color.set_data(ReadFileBytes(dir + "/color/" + std::to_string(i) + ".png"));
  SetIntrinsics(*frame.mutable_intrinsics(), 518.0, 519.0, 325.5, 253.5);
  return frame;
}

Pose SlambookPose(int i) {
  std::ifstream in(DataPath("rgbd/slambook2_ch5/pose.txt"));
  std::string line;
  for (int k = 1; k <= i && std::getline(in, line); ++k) {
  }
  std::istringstream s(line);
  double tx = 0, ty = 0, tz = 0, qx = 0, qy = 0, qz = 0, qw = 1;
  s >> tx >> ty >> tz >> qx >> qy >> qz >> qw;
  Pose X = Pose::Identity();
  X.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(tx, ty, tz);
  return X;
}

}  // namespace graspd::server::testing

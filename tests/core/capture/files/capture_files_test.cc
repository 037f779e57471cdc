// The capture file readers: the real fox transforms.json, and small
// hand-written transforms.json / ARKit-style fixtures in a temp folder.
#include "core/capture/files/capture_files.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/support/test_data.h"

namespace graspd {
namespace {

namespace fs = std::filesystem;

class CaptureFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("graspd_capture_files_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "images");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  // A 64x48 colour PNG whose pixel (0, 0) is red (R = 255).
  void WriteImage(const std::string& name, int width = 64, int height = 48) {
    cv::Mat bgr(height, width, CV_8UC3, cv::Scalar(10, 20, 30));
    bgr.at<cv::Vec3b>(0, 0) = cv::Vec3b(0, 0, 255);
    ASSERT_TRUE(cv::imwrite((dir_ / name).string(), bgr));
  }

  fs::path dir_;
};

constexpr const char* kIdentity = "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]";

std::string TransformsJson(const std::string& frames, const std::string& top = "") {
  return "{\"fl_x\": 50, \"fl_y\": 51, \"cx\": 32, \"cy\": 24, \"w\": 64, \"h\": 48, "
         "\"k1\": 0.1, \"k2\": 0.0, \"p1\": 0.0, \"p2\": 0.0" +
         top + ", \"frames\": [" + frames + "]}";
}

std::string Frame(const std::string& file, const std::string& matrix = kIdentity) {
  return "{\"file_path\": \"" + file + "\", \"transform_matrix\": " + matrix + "}";
}

TEST(CaptureFilesFox, FiftyFramesAndSeventeenSkipped) {
  const fs::path path = testing::DataPath("phone/instant_ngp_fox/transforms.json");
  GRASPD_REQUIRE_DATA(path);
  Result<CaptureFileSet> set = ReadTransformsJson(path.string());
  ASSERT_TRUE(set.ok()) << set.error().ToString();
  EXPECT_EQ(set->frames.size(), 50u);
  ASSERT_EQ(set->skipped.size(), 17u);
  EXPECT_EQ(set->skipped[0], "images/0005.jpg: listed but missing");
  EXPECT_EQ(set->frames[0].name, "0001.jpg");
  EXPECT_EQ(set->convention, CapturePoseConvention::kOpenGl);
  EXPECT_FALSE(set->meters_per_unit.has_value());
  EXPECT_DOUBLE_EQ(set->camera.intrinsics.fx_px, 1375.52);
  EXPECT_DOUBLE_EQ(set->camera.intrinsics.cy_px, 965.268);
  EXPECT_EQ(set->camera.intrinsics.width_px, 1080u);
  EXPECT_EQ(set->camera.intrinsics.height_px, 1920u);
  ASSERT_EQ(set->camera.distortion.size(), 4u);
  EXPECT_DOUBLE_EQ(set->camera.distortion[0], 0.0578421);

  // The folder dispatches to the same reader.
  Result<CaptureFileSet> by_folder = ReadCaptureFiles(path.parent_path().string());
  ASSERT_TRUE(by_folder.ok()) << by_folder.error().ToString();
  EXPECT_EQ(by_folder->frames.size(), 50u);

  Result<std::vector<CaptureFrame>> frames = LoadCaptureFrames(*set, 0.1, 2);
  ASSERT_TRUE(frames.ok()) << frames.error().ToString();
  ASSERT_EQ(frames->size(), 2u);
  EXPECT_EQ((*frames)[0].image.width_px, 1080u);
  EXPECT_EQ((*frames)[0].image.rgb.size(), 1080u * 1920u * 3u);
  // OpenCV's optical axis is OpenGL's -z; translation scaled to metres.
  const auto& m = set->frames[0].camera_to_world;
  EXPECT_NEAR((*frames)[0].X_WC.linear()(0, 2), -m[2], 1e-6);
  EXPECT_NEAR((*frames)[0].X_WC.translation().x(), 0.1 * m[3], 1e-9);
}

TEST_F(CaptureFilesTest, PerFrameIntrinsicsMustAgree) {
  WriteImage("images/a.png");
  auto frame = [](double fl_x) {
    return "{\"file_path\": \"images/a.png\", \"transform_matrix\": " + std::string(kIdentity) +
           ", \"fl_x\": " + std::to_string(fl_x) +
           ", \"fl_y\": 51, \"cx\": 32, \"cy\": 24, \"w\": 64, \"h\": 48}";
  };
  Result<CaptureFileSet> same = ReadTransformsJson(
      Write("transforms.json", "{\"frames\": [" + frame(50) + "," + frame(50) + "]}"));
  ASSERT_TRUE(same.ok()) << same.error().ToString();
  EXPECT_EQ(same->frames.size(), 2u);
  EXPECT_EQ(same->camera.intrinsics.fx_px, 50.0);
  Result<CaptureFileSet> differ = ReadTransformsJson(
      Write("transforms.json", "{\"frames\": [" + frame(50) + "," + frame(60) + "]}"));
  ASSERT_FALSE(differ.ok());
  EXPECT_EQ(differ.error().field, "frames[1].fl_x");
}

TEST_F(CaptureFilesTest, SharedIntrinsicsPathsWithoutExtensionAndMissingImages) {
  WriteImage("images/a.png");
  WriteImage("images/b.jpg");
  Result<CaptureFileSet> set = ReadTransformsJson(Write(
      "transforms.json",
      TransformsJson(Frame("images/a") + "," + Frame("images/b") + "," + Frame("images/c.png"))));
  ASSERT_TRUE(set.ok()) << set.error().ToString();
  ASSERT_EQ(set->frames.size(), 2u);
  EXPECT_EQ(set->frames[0].name, "a.png");
  EXPECT_EQ(set->frames[1].name, "b.jpg");
  EXPECT_EQ(set->skipped, (std::vector<std::string>{"images/c.png: listed but missing"}));
  EXPECT_EQ(set->camera.intrinsics.fy_px, 51.0);
  EXPECT_EQ(set->camera.distortion, (std::vector<double>{0.1, 0.0, 0.0, 0.0}));
  Result<std::vector<CaptureFrame>> frames = LoadCaptureFrames(*set, 1.0);
  ASSERT_TRUE(frames.ok()) << frames.error().ToString();
  EXPECT_EQ((*frames)[0].image.rgb[0], 255) << "decoded as RGB, not BGR";
  EXPECT_EQ((*frames)[0].image.rgb[2], 0);
}

TEST_F(CaptureFilesTest, FocalLengthFromCameraAngle) {
  WriteImage("images/a.png");
  Result<CaptureFileSet> set =
      ReadTransformsJson(Write("transforms.json",
                               "{\"camera_angle_x\": 1.5707963267948966, \"w\": 64, \"h\": 48, "
                               "\"frames\": [" +
                                   Frame("images/a.png") + "]}"));
  ASSERT_TRUE(set.ok()) << set.error().ToString();
  EXPECT_NEAR(set->camera.intrinsics.fx_px, 32.0, 1e-9);
  EXPECT_EQ(set->camera.intrinsics.cx_px, 32.0);
  EXPECT_TRUE(set->camera.distortion.empty());
}

TEST_F(CaptureFilesTest, MissingKeysAreNamed) {
  WriteImage("images/a.png");
  auto field_of = [&](const std::string& json) {
    Result<CaptureFileSet> set = ReadTransformsJson(Write("transforms.json", json));
    EXPECT_FALSE(set.ok());
    if (set.ok()) return std::string();
    EXPECT_EQ(set.error().code, ErrorCode::kInvalidArgument);
    return set.error().field;
  };
  EXPECT_EQ(field_of("{\"w\": 64, \"h\": 48, \"frames\": [" + Frame("images/a.png") + "]}"),
            "fl_x");
  EXPECT_EQ(field_of("{\"fl_x\": 50, \"h\": 48, \"frames\": [" + Frame("images/a.png") + "]}"),
            "w");
  EXPECT_EQ(field_of(TransformsJson("{\"file_path\": \"images/a.png\"}")),
            "frames[0].transform_matrix");
  EXPECT_EQ(field_of(TransformsJson("{\"transform_matrix\": " + std::string(kIdentity) + "}")),
            "frames[0].file_path");
  EXPECT_EQ(field_of("{\"fl_x\": 50}"), "frames");
  EXPECT_EQ(field_of(TransformsJson(Frame("images/a.png", "[[1,0,0],[0,1,0]]"))),
            "frames[0].transform_matrix");
  EXPECT_EQ(field_of(TransformsJson(Frame("images/a.png"), ", \"camera_model\": \"FISHEYE\"")),
            "camera_model");
  EXPECT_EQ(field_of("[1, 2]"), "transforms.json");
  EXPECT_EQ(field_of("{not json"), "transforms.json");
}

TEST_F(CaptureFilesTest, NonRigidMatrixNamesTheFramesField) {
  WriteImage("images/a.png");
  const std::string scaled = "[[2,0,0,0],[0,2,0,0],[0,0,2,0],[0,0,0,1]]";
  const std::string mirror = "[[-1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]";
  const std::string nan_row = "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]";
  for (const std::string& matrix : {scaled, mirror, nan_row}) {
    Result<CaptureFileSet> set =
        ReadTransformsJson(Write("transforms.json", TransformsJson(Frame("images/a.png") + "," +
                                                                   Frame("images/a.png", matrix))));
    ASSERT_FALSE(set.ok()) << matrix;
    EXPECT_EQ(set.error().field, "frames[1].transform_matrix");
    EXPECT_NE(set.error().message.find("rigid"), std::string::npos) << set.error().message;
  }
}

TEST_F(CaptureFilesTest, MissingFileIsNotFound) {
  Result<CaptureFileSet> set = ReadTransformsJson((dir_ / "nothing.json").string());
  ASSERT_FALSE(set.ok());
  EXPECT_EQ(set.error().code, ErrorCode::kNotFound);
  Result<CaptureFileSet> folder = ReadCaptureFiles(dir_.string());
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.error().code, ErrorCode::kNotFound);
}

TEST_F(CaptureFilesTest, UndecodableImageNamesTheFrame) {
  WriteImage("images/a.png");
  Write("images/b.png", "this is not a PNG file at all");
  Result<CaptureFileSet> set = ReadTransformsJson(Write(
      "transforms.json", TransformsJson(Frame("images/a.png") + "," + Frame("images/b.png"))));
  ASSERT_TRUE(set.ok()) << set.error().ToString();
  Result<std::vector<CaptureFrame>> frames = LoadCaptureFrames(*set, 1.0);
  ASSERT_FALSE(frames.ok());
  EXPECT_EQ(frames.error().field, "frames[1].image");
  EXPECT_NE(frames.error().message.find("decode"), std::string::npos);
  // The first frame alone loads.
  EXPECT_TRUE(LoadCaptureFrames(*set, 1.0, 1).ok());
}

TEST_F(CaptureFilesTest, ImageOfTheWrongSizeNamesTheFrame) {
  WriteImage("images/a.png", 32, 24);
  Result<CaptureFileSet> set =
      ReadTransformsJson(Write("transforms.json", TransformsJson(Frame("images/a.png"))));
  ASSERT_TRUE(set.ok()) << set.error().ToString();
  Result<std::vector<CaptureFrame>> frames = LoadCaptureFrames(*set, 1.0);
  ASSERT_FALSE(frames.ok());
  EXPECT_EQ(frames.error().field, "frames[0].image");
  EXPECT_NE(frames.error().message.find("32x24"), std::string::npos) << frames.error().message;
}

std::string ArkitJson(const std::string& frames) {
  return "{\"format\": \"graspd.arkit_capture\", \"version\": 1, "
         "\"camera\": {\"width\": 64, \"height\": 48, \"fx\": 50, \"fy\": 50, \"cx\": 31.5, "
         "\"cy\": 23.5}, \"frames\": [" +
         frames + "]}";
}

TEST_F(CaptureFilesTest, ArkitCaptureWithDepthAndFeaturePoints) {
  WriteImage("images/a.png");
  WriteImage("images/b.png");
  cv::Mat depth(12, 16, CV_16U, cv::Scalar(1500));  // 1.5 m at 1 mm per unit
  ASSERT_TRUE(cv::imwrite((dir_ / "depth_a.png").string(), depth));
  const std::string pose_b = "[[1,0,0,0.5],[0,1,0,0],[0,0,1,2],[0,0,0,1]]";
  const std::string frames =
      "{\"image\": \"images/a.png\", \"camera_to_world\": " + std::string(kIdentity) +
      ", \"depth\": {\"file\": \"depth_a.png\", \"scale_m\": 0.001}, \"feature_points\": "
      "[{\"id\": 7, \"p_W\": [0.1, 0.2, -1.0]}, {\"id\": \"18446744073709551615\", \"p_W\": "
      "[0, 0, -2]}]},"
      "{\"image\": \"images/b.png\", \"camera_to_world\": " +
      pose_b + ", \"feature_points\": [{\"id\": 7, \"p_W\": [0.12, 0.2, -1.0]}]}";
  Write("capture.json", ArkitJson(frames));
  Result<CaptureFileSet> set = ReadCaptureFiles(dir_.string());
  ASSERT_TRUE(set.ok()) << set.error().ToString();
  EXPECT_EQ(set->convention, CapturePoseConvention::kOpenGl);
  ASSERT_TRUE(set->meters_per_unit.has_value());
  EXPECT_EQ(*set->meters_per_unit, 1.0);
  ASSERT_EQ(set->frames.size(), 2u);
  ASSERT_EQ(set->frames[0].features.size(), 2u);
  EXPECT_EQ(set->frames[0].features[1].id, 18446744073709551615ull);
  EXPECT_EQ(set->camera.intrinsics.cx_px, 31.5);

  Result<std::vector<CaptureFrame>> loaded = LoadCaptureFrames(*set, 1.0);
  ASSERT_TRUE(loaded.ok()) << loaded.error().ToString();
  const CaptureFrame& a = (*loaded)[0];
  ASSERT_TRUE(a.depth.has_value());
  EXPECT_EQ(a.depth->width_px, 16u);
  EXPECT_FLOAT_EQ(a.depth->at(3, 4), 1.5f);
  EXPECT_FALSE((*loaded)[1].depth.has_value());
  // ARKit's camera looks down its -z: OpenCV's z is world -z for the identity.
  EXPECT_TRUE(a.X_WC.linear().isApprox(Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()));
  EXPECT_TRUE((*loaded)[1].X_WC.translation().isApprox(Eigen::Vector3d(0.5, 0, 2)));
  EXPECT_TRUE((*loaded)[1].features[0].p_W.isApprox(Eigen::Vector3d(0.12, 0.2, -1.0)));
}

TEST_F(CaptureFilesTest, ArkitErrorsNameTheKey) {
  WriteImage("images/a.png");
  auto field_of = [&](const std::string& json) {
    Result<CaptureFileSet> set = ReadArkitCapture(Write("capture.json", json));
    EXPECT_FALSE(set.ok());
    return set.ok() ? std::string() : set.error().field;
  };
  const std::string frame_a =
      "{\"image\": \"images/a.png\", \"camera_to_world\": " + std::string(kIdentity) + "}";
  EXPECT_EQ(field_of("{\"format\": \"graspd.arkit_capture\", \"version\": 1, \"camera\": "
                     "{\"width\": 64, \"height\": 48, \"fy\": 50, \"cx\": 1, \"cy\": 1}, "
                     "\"frames\": []}"),
            "camera.fx");
  EXPECT_EQ(field_of("{\"format\": \"other\", \"version\": 1}"), "format");
  EXPECT_EQ(field_of(ArkitJson("{\"image\": \"images/a.png\"}")), "frames[0].camera_to_world");
  EXPECT_EQ(field_of(ArkitJson(frame_a + ", {\"image\": \"images/a.png\", \"camera_to_world\": "
                                         "[[1,0,0,0],[0,1,0.5,0],[0,0,1,0],[0,0,0,1]]}")),
            "frames[1].camera_to_world");
  EXPECT_EQ(field_of(ArkitJson(
                "{\"image\": \"images/a.png\", \"camera_to_world\": " + std::string(kIdentity) +
                ", \"feature_points\": [{\"id\": -3, \"p_W\": [0, 0, 0]}]}")),
            "frames[0].feature_points[0].id");
  EXPECT_EQ(field_of(ArkitJson("{\"image\": \"images/a.png\", \"camera_to_world\": " +
                               std::string(kIdentity) + ", \"depth\": {\"scale_m\": 0.001}}")),
            "frames[0].depth.file");
}

TEST(CameraToWorldToPose, ConventionsUnitsAndRigidity) {
  std::array<double, 16> m = {1, 0, 0, 2, 0, 1, 0, 3, 0, 0, 1, 4, 0, 0, 0, 1};
  Result<Pose> cv_pose = CameraToWorldToPose(m, CapturePoseConvention::kOpenCv, 0.5, "f");
  ASSERT_TRUE(cv_pose.ok());
  EXPECT_TRUE(cv_pose->linear().isIdentity());
  EXPECT_TRUE(cv_pose->translation().isApprox(Eigen::Vector3d(1, 1.5, 2)));
  Result<Pose> gl_pose = CameraToWorldToPose(m, CapturePoseConvention::kOpenGl, 1.0, "f");
  ASSERT_TRUE(gl_pose.ok());
  EXPECT_TRUE(gl_pose->linear().isApprox(Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()));
  std::array<double, 16> bad = m;
  bad[0] = std::numeric_limits<double>::quiet_NaN();
  Result<Pose> nan_pose = CameraToWorldToPose(bad, CapturePoseConvention::kOpenGl, 1.0, "x.y");
  ASSERT_FALSE(nan_pose.ok());
  EXPECT_EQ(nan_pose.error().field, "x.y");
  EXPECT_FALSE(CameraToWorldToPose(m, CapturePoseConvention::kOpenGl, 0.0, "f").ok());
}

}  // namespace
}  // namespace graspd

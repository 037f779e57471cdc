// ReadOpenCvCameraYaml on OpenCV's tutorial calibration and ValidateCameraModel
// on every bad member.
#include "core/markers/camera_model.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "tests/support/test_data.h"

namespace graspd {
namespace {

TEST(CameraModelTest, ReadsOpenCvTutorialCameraParams) {
  const auto path = testing::DataPath("aruco/opencv_contrib/tutorial_camera_params.yml");
  GRASPD_REQUIRE_DATA(path);
  const Result<CameraModel> r = ReadOpenCvCameraYaml(testing::ReadFileBytes(path));
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_DOUBLE_EQ(r->fx_px, 628.158);
  EXPECT_DOUBLE_EQ(r->fy_px, 628.156);
  EXPECT_DOUBLE_EQ(r->cx_px, 324.099);
  EXPECT_DOUBLE_EQ(r->cy_px, 260.908);
  ASSERT_EQ(r->distortion.size(), 5u);
  EXPECT_DOUBLE_EQ(r->distortion[0], 0.0995485);
  EXPECT_DOUBLE_EQ(r->distortion[3], 0.00336531);
  // The tutorial file has no image size: left for the caller.
  EXPECT_EQ(r->width_px, 0u);
  EXPECT_EQ(r->height_px, 0u);
}

TEST(CameraModelTest, ReadsImageSizeAndRowDistortion) {
  const std::string yaml =
      "%YAML:1.0\nimage_width: 640\nimage_height: 480\n"
      "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
      "   data: [ 500., 0., 320., 0., 510., 240., 0., 0., 1. ]\n"
      "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 4\n   dt: d\n"
      "   data: [ 0.1, -0.2, 0.001, 0.002 ]\n";
  const Result<CameraModel> r = ReadOpenCvCameraYaml(yaml);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(r->width_px, 640u);
  EXPECT_EQ(r->height_px, 480u);
  EXPECT_DOUBLE_EQ(r->fy_px, 510.0);
  EXPECT_EQ(r->distortion.size(), 4u);
}

TEST(CameraModelTest, BadYamlNamesTheKey) {
  const auto expect_field = [](const std::string& yaml, const std::string& field) {
    const Result<CameraModel> r = ReadOpenCvCameraYaml(yaml);
    ASSERT_FALSE(r.ok()) << yaml;
    EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
    EXPECT_EQ(r.error().field, field) << r.error().ToString();
  };
  expect_field("", "camera_yaml");
  expect_field("%YAML:1.0\n{ [ unbalanced", "camera_yaml");
  expect_field("%YAML:1.0\nimage_width: 640\n", "camera_yaml.camera_matrix");
  expect_field(
      "%YAML:1.0\ncamera_matrix: !!opencv-matrix\n   rows: 2\n   cols: 2\n   dt: d\n"
      "   data: [ 1., 0., 0., 1. ]\n",
      "camera_yaml.camera_matrix");
  expect_field(
      "%YAML:1.0\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
      "   data: [ -5., 0., 320., 0., 510., 240., 0., 0., 1. ]\n",
      "camera_yaml.fx_px");
  expect_field(
      "%YAML:1.0\nimage_width: -3\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n"
      "   dt: d\n   data: [ 5., 0., 320., 0., 510., 240., 0., 0., 1. ]\n",
      "camera_yaml.image_width");
}

TEST(CameraModelTest, ValidateNamesEachBadMember) {
  const CameraModel good{640, 480, 500, 500, 320, 240, {0.1, 0.0, 0.0, 0.0, 0.0}};
  EXPECT_FALSE(ValidateCameraModel(good).has_value());
  const auto field_of = [](CameraModel c) {
    const MaybeError e = ValidateCameraModel(c, "cam");
    return e ? e->field : std::string("ok");
  };
  CameraModel c = good;
  c.width_px = 0;
  EXPECT_EQ(field_of(c), "cam.width_px");
  c = good;
  c.fy_px = std::numeric_limits<double>::infinity();
  EXPECT_EQ(field_of(c), "cam.fy_px");
  c = good;
  c.cx_px = std::nan("");
  EXPECT_EQ(field_of(c), "cam.cx_px");
  c = good;
  c.distortion = {0.1, 0.2, 0.3};
  EXPECT_EQ(field_of(c), "cam.distortion");
}

}  // namespace
}  // namespace graspd

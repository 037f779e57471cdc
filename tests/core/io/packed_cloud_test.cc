// UnpackCloud / PackCloud: layouts a ROS or Foxglove sender produces, and
// every validation error naming its field.
#include "core/io/packed_cloud.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "tests/core/io/io_test_util.h"

namespace graspd {
namespace {

using testing::IsInvalidArgument;

template <typename T>
void PutAt(std::string& data, std::size_t offset, T v) {
  std::memcpy(data.data() + offset, &v, sizeof(T));
}

PackedCloudView XyzView(const std::string& data, std::uint32_t width, std::uint32_t height,
                        std::uint32_t point_step = 12) {
  PackedCloudView v;
  v.width = width;
  v.height = height;
  v.point_step_bytes = point_step;
  v.fields = {{"x", 0, PackedFieldType::kFloat32, 1},
              {"y", 4, PackedFieldType::kFloat32, 1},
              {"z", 8, PackedFieldType::kFloat32, 1}};
  v.data = data;
  return v;
}

TEST(UnpackCloudTest, Float32Xyz) {
  std::string data(3 * 12, '\0');
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) PutAt(data, 12 * i + 4 * k, static_cast<float>(10 * i + k));
  }
  PackedCloudView view = XyzView(data, 3, 1);
  view.frame_id = "camera";
  const Result<PointCloud> r = UnpackCloud(view);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(r->size(), 3u);
  EXPECT_EQ(r->frame_id, "camera");
  EXPECT_EQ(r->points[2], Eigen::Vector3f(20, 21, 22));
  EXPECT_FALSE(r->has_colors());
}

TEST(UnpackCloudTest, Float64XyzWithUnsetCount) {
  std::string data(2 * 24, '\0');
  for (int i = 0; i < 2; ++i) {
    for (int k = 0; k < 3; ++k) PutAt(data, 24 * i + 8 * k, 0.5 * i - k);
  }
  PackedCloudView view;
  view.width = 2;
  view.point_step_bytes = 24;
  view.fields = {{"z", 16, PackedFieldType::kFloat64, 0},  // proto3 default count
                 {"x", 0, PackedFieldType::kFloat64, 0},
                 {"y", 8, PackedFieldType::kFloat64, 0}};
  view.data = data;
  const Result<PointCloud> r = UnpackCloud(view);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(r->points[1], Eigen::Vector3f(0.5f, -0.5f, -1.5f));
}

TEST(UnpackCloudTest, PackedRgbAsUint32OrFloat) {
  for (const PackedFieldType type : {PackedFieldType::kUint32, PackedFieldType::kFloat32}) {
    std::string data(2 * 16, '\0');
    PutAt(data, 12, 0xFF112233u);
    PutAt(data, 28, 0x00ABCDEFu);
    PackedCloudView view = XyzView(data, 2, 1, 16);
    view.fields.push_back({"rgb", 12, type, 1});
    const Result<PointCloud> r = UnpackCloud(view);
    ASSERT_TRUE(r.ok()) << r.error().ToString();
    ASSERT_TRUE(r->has_colors());
    EXPECT_EQ(r->colors[0], (Rgb{0x11, 0x22, 0x33}));
    EXPECT_EQ(r->colors[1], (Rgb{0xAB, 0xCD, 0xEF}));
  }
}

TEST(UnpackCloudTest, SeparateChannelsAndNormals) {
  std::string data(28, '\0');
  data[12] = 10, data[13] = 20, data[14] = static_cast<char>(230);
  PutAt(data, 16, 0.f), PutAt(data, 20, 1.f), PutAt(data, 24, 0.f);
  // Normals sit in the record as normal_x at 16 .. normal_z at 24; the record is 28 bytes.
  PackedCloudView view = XyzView(data, 1, 1, 28);
  view.fields.push_back({"r", 12, PackedFieldType::kUint8, 1});
  view.fields.push_back({"g", 13, PackedFieldType::kUint8, 1});
  view.fields.push_back({"b", 14, PackedFieldType::kUint8, 1});
  view.fields.push_back({"normal_x", 16, PackedFieldType::kFloat32, 1});
  view.fields.push_back({"normal_y", 20, PackedFieldType::kFloat32, 1});
  view.fields.push_back({"normal_z", 24, PackedFieldType::kFloat32, 1});
  const Result<PointCloud> r = UnpackCloud(view);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(r->colors[0], (Rgb{10, 20, 230}));
  EXPECT_EQ(r->normals[0], Eigen::Vector3f(0, 1, 0));
}

TEST(UnpackCloudTest, OrganizedWithRowPadding) {
  const std::uint32_t width = 3, height = 2, step = 16, row_step = 64;  // 16 bytes of padding
  std::string data(height * row_step, static_cast<char>(0xAB));
  for (std::uint32_t v = 0; v < height; ++v) {
    for (std::uint32_t u = 0; u < width; ++u) {
      for (int k = 0; k < 3; ++k)
        PutAt(data, v * row_step + u * step + 4 * k, float(100 * v + 10 * u + k));
    }
  }
  PackedCloudView view = XyzView(data, width, height, step);
  view.row_step_bytes = row_step;
  const Result<PointCloud> r = UnpackCloud(view);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_TRUE(r->organized());
  EXPECT_EQ(r->width, 3u);
  EXPECT_EQ(r->height, 2u);
  EXPECT_EQ(r->points[4], Eigen::Vector3f(110, 111, 112));  // row 1, column 1
  EXPECT_EQ(r->points[5], Eigen::Vector3f(120, 121, 122));
}

TEST(UnpackCloudTest, EachValidationErrorNamesItsField) {
  const std::string data(48, '\0');
  PackedCloudView v = XyzView(data, 4, 1);
  EXPECT_TRUE(UnpackCloud(v).ok());

  PackedCloudView zero_width = v;
  zero_width.width = 0;
  EXPECT_TRUE(IsInvalidArgument(UnpackCloud(zero_width), "cloud.width"));
  PackedCloudView zero_height = v;
  zero_height.height = 0;
  EXPECT_TRUE(IsInvalidArgument(UnpackCloud(zero_height), "cloud.height"));
  EXPECT_TRUE(IsInvalidArgument(UnpackCloud(v, "cloud", 3), "cloud.width"));
  PackedCloudView zero_step = v;
  zero_step.point_step_bytes = 0;
  EXPECT_TRUE(IsInvalidArgument(UnpackCloud(zero_step), "cloud.point_step_bytes"));
  PackedCloudView overrun = v;
  overrun.fields[2].offset_bytes = 9;
  EXPECT_TRUE(IsInvalidArgument(UnpackCloud(overrun), "cloud.fields"));
  PackedCloudView missing = v;
  missing.fields.pop_back();
  const Result<PointCloud> missing_z = UnpackCloud(missing);
  EXPECT_TRUE(IsInvalidArgument(missing_z, "cloud.fields"));
  EXPECT_NE(missing_z.error().message.find("'z'"), std::string::npos);
  PackedCloudView int_x = v;
  int_x.fields[0].type = PackedFieldType::kInt32;
  EXPECT_TRUE(IsInvalidArgument(UnpackCloud(int_x), "cloud.fields"));
  PackedCloudView duplicate = v;
  duplicate.fields.push_back({"x", 0, PackedFieldType::kFloat32, 1});
  EXPECT_TRUE(IsInvalidArgument(UnpackCloud(duplicate), "cloud.fields"));
  PackedCloudView bad_rgb = v;
  bad_rgb.fields.push_back({"rgb", 8, PackedFieldType::kUint16, 1});
  EXPECT_TRUE(IsInvalidArgument(UnpackCloud(bad_rgb), "cloud.fields"));
  PackedCloudView short_rows = v;
  short_rows.row_step_bytes = 40;
  EXPECT_TRUE(IsInvalidArgument(UnpackCloud(short_rows), "cloud.row_step_bytes"));
  const std::string short_data(47, '\0');
  PackedCloudView truncated = XyzView(short_data, 4, 1);
  EXPECT_TRUE(IsInvalidArgument(UnpackCloud(truncated, "scene.cloud"), "scene.cloud.data"));

  const std::string thousand(1000, '\0');
  PackedCloudView vga = XyzView(thousand, 640, 480, 4);
  vga.fields = {{"x", 0, PackedFieldType::kFloat32, 1},
                {"y", 0, PackedFieldType::kFloat32, 1},
                {"z", 0, PackedFieldType::kFloat32, 1}};
  const Result<PointCloud> size_error = UnpackCloud(vga);
  ASSERT_TRUE(IsInvalidArgument(size_error, "cloud.data"));
  EXPECT_EQ(size_error.error().message, "data: 1000 bytes, expected height*row_step = 1228800");
}

TEST(PackCloudTest, RoundTripsThroughUnpack) {
  const PointCloud cloud = testing::MakeTestCloud(6, 4, true, false);
  const PackedCloud packed = PackCloud(cloud);
  EXPECT_EQ(packed.point_step_bytes, 16u);
  EXPECT_EQ(packed.row_step_bytes, 6u * 16u);
  EXPECT_EQ(packed.data.size(), 24u * 16u);
  PackedCloudView view{
      packed.width,          packed.height, packed.fields,  packed.point_step_bytes,
      packed.row_step_bytes, packed.data,   packed.frame_id};
  const Result<PointCloud> back = UnpackCloud(view);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  testing::ExpectSameCloud(cloud, *back);

  const PackedCloud plain = PackCloud(testing::MakeTestCloud(5, 1, false, false));
  EXPECT_EQ(plain.point_step_bytes, 12u);
  EXPECT_EQ(plain.fields.size(), 3u);
}

}  // namespace
}  // namespace graspd

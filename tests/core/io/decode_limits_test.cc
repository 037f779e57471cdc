// DecodeLimits: a cloud file's declared points and an image's declared pixels
// are checked against the caller's limits before anything is allocated, and
// the admit hook hears the decoded size first and can refuse it. Tiny
// hand-built fixtures: headers that declare far more than their bodies hold.
#include "core/io/decode_limits.h"

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "core/io/cloud_file.h"
#include "core/io/lzf.h"
#include "core/io/rgbd_image.h"

namespace graspd {
namespace {

std::string PcdHeader(std::uint64_t points, const char* data) {
  return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
         std::to_string(points) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         std::to_string(points) + "\nDATA " + data + "\n";
}

void AppendLittle32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

// A valid binary_compressed PCD of `points` points at the origin.
std::string CompressedPcd(std::uint32_t points) {
  const std::string soa(std::size_t{points} * 12, '\0');
  const std::string packed = io_internal::LzfCompress(soa);
  std::string pcd = PcdHeader(points, "binary_compressed");
  AppendLittle32(pcd, static_cast<std::uint32_t>(packed.size()));
  AppendLittle32(pcd, static_cast<std::uint32_t>(soa.size()));
  return pcd + packed;
}

// A PNG signature and IHDR declaring width x height (16-bit grey), no pixel data.
std::string PngHeaderOnly(std::uint32_t width, std::uint32_t height) {
  std::string png("\x89PNG\r\n\x1a\n", 8);
  png.append(std::string("\0\0\0\x0d", 4)).append("IHDR");
  for (std::uint32_t v : {width, height}) {
    for (int i = 3; i >= 0; --i) png.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  png.append(std::string("\x10\0\0\0\0", 5)).append(std::string(4, '\0'));  // depth 16, CRC
  return png;
}

DecodeLimits PointLimit(std::uint64_t max_points) {
  DecodeLimits limits;
  limits.max_points = max_points;
  limits.max_points_name = "limits.max_decoded_points";
  return limits;
}

TEST(DecodeLimitsTest, CompressedPcdOverThePointLimitIsRefusedBeforeDecoding) {
  const std::string pcd = CompressedPcd(1000);
  ASSERT_TRUE(ReadPcd(pcd, "cloud_file.data", PointLimit(1000)).ok());
  const Result<PointCloud> r = ReadPcd(pcd, "cloud_file.data", PointLimit(999));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kResourceExhausted) << r.error().ToString();
  EXPECT_EQ(r.error().field, "limits.max_decoded_points");
  EXPECT_NE(r.error().message.find("1000 points"), std::string::npos) << r.error().message;
}

TEST(DecodeLimitsTest, BombHeaderIsResourceExhaustedNotParsedFurther) {
  // 100 million declared points (1.2 GB decoded) in a few hundred bytes.
  std::string bomb = PcdHeader(100'000'000, "binary_compressed");
  AppendLittle32(bomb, 13'700'000);
  AppendLittle32(bomb, 1'200'000'000);
  bomb.append(64, '\0');
  const Result<PointCloud> r = ReadPcd(bomb, "chunk", PointLimit(1 << 24));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kResourceExhausted) << r.error().ToString();
  EXPECT_EQ(r.error().field, "limits.max_decoded_points");
  // A binary body declaring as much is refused the same way.
  const std::string binary = PcdHeader(100'000'000, "binary") + std::string(64, '\0');
  const Result<PointCloud> b = ReadPcd(binary, "chunk", PointLimit(1 << 24));
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().code, ErrorCode::kResourceExhausted) << b.error().ToString();
}

TEST(DecodeLimitsTest, PlyVertexCountOverThePointLimitIsRefused) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n0 0 0\n1 1 1\n2 2 2\n";
  ASSERT_TRUE(ReadPly(ply, "cloud", PointLimit(3)).ok());
  const Result<PointCloud> r = ReadPly(ply, "cloud", PointLimit(2));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kResourceExhausted) << r.error().ToString();
  EXPECT_EQ(r.error().field, "limits.max_decoded_points");
}

TEST(DecodeLimitsTest, AdmitHearsTheDecodedSizeFirstAndCanRefuse) {
  const std::string pcd = CompressedPcd(100);
  DecodeLimits limits;
  std::uint64_t heard = 0;
  limits.admit = [&heard](std::uint64_t bytes) -> MaybeError {
    heard = bytes;
    return Error{ErrorCode::kResourceExhausted, "limits.max_decoded_bytes_in_flight", "full"};
  };
  const Result<PointCloud> r = ReadCloudFile(pcd, CloudFileFormat::kPcd, "cloud_file.data", limits);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().field, "limits.max_decoded_bytes_in_flight");
  EXPECT_GE(heard, 100 * 12u);  // at least the points themselves
  limits.admit = [](std::uint64_t) -> MaybeError { return std::nullopt; };
  EXPECT_TRUE(ReadCloudFile(pcd, CloudFileFormat::kPcd, "cloud_file.data", limits).ok());
}

TEST(DecodeLimitsTest, PngDeclaringMorePixelsThanTheLimitIsRefusedBeforeDecoding) {
  // 33 bytes that declare 8192 x 8192 (2^26) 16-bit pixels.
  const std::string png = PngHeaderOnly(8192, 8192);
  const ImageView depth{0, 0, ImageEncoding::kPng, png, 0.001};
  const PinholeIntrinsics k{8192, 8192, 500, 500, 4096, 4096};
  DecodeLimits limits;
  limits.max_pixels = std::uint64_t{1} << 24;
  limits.max_pixels_name = "limits.max_decoded_pixels";
  bool admitted = false;
  limits.admit = [&admitted](std::uint64_t) -> MaybeError {
    admitted = true;
    return std::nullopt;
  };
  const Result<RgbdImages> r = DecodeRgbd(depth, nullptr, k, "rgbd", limits);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kResourceExhausted) << r.error().ToString();
  EXPECT_EQ(r.error().field, "limits.max_decoded_pixels");
  EXPECT_NE(r.error().message.find("67108864 pixels"), std::string::npos) << r.error().message;
  EXPECT_FALSE(admitted);
}

TEST(DecodeLimitsTest, RgbdAdmitHearsTheDecodedSize) {
  const std::string raw(4 * 3 * 2, '\x01');
  const ImageView depth{4, 3, ImageEncoding::kDepthU16, raw, 0.001};
  DecodeLimits limits;
  std::uint64_t heard = 0;
  limits.admit = [&heard](std::uint64_t bytes) -> MaybeError {
    heard = bytes;
    return std::nullopt;
  };
  ASSERT_TRUE(DecodeRgbd(depth, nullptr, {4, 3, 2, 2, 1.5, 1}, "rgbd", limits).ok());
  EXPECT_GE(heard, 12 * kDecodedBytesPerPoint);  // enough for the back-projected cloud too
}

}  // namespace
}  // namespace graspd

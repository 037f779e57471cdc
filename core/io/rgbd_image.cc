// RgbdToCloud: validation, decoding (raw or PNG/JPEG through OpenCV) and
// pinhole back-projection.
#include "core/io/rgbd_image.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/io/byte_order.h"
#include "core/io/image_header.h"

namespace graspd {
namespace {

// 8k x 8k: far above any depth camera, low enough that a wrong header cannot
// make us allocate gigabytes.
constexpr std::uint64_t kMaxPixels = std::uint64_t{1} << 26;

// A depth or colour image after validation: either raw bytes or a decoded Mat.
struct Pixels {
  cv::Mat decoded;            // empty for raw input
  const char* raw = nullptr;  // row-major, tightly packed
  std::size_t bytes_per_pixel = 0;
  std::uint32_t width = 0;
  const char* Row(std::uint32_t v) const {
    return decoded.empty() ? raw + std::size_t{v} * width * bytes_per_pixel
                           : reinterpret_cast<const char*>(decoded.ptr(static_cast<int>(v)));
  }
};

std::string Describe(const cv::Mat& m) {
  const int depth = m.depth();
  const char* bits = depth == CV_8U ? "8-bit" : depth == CV_16U ? "16-bit" : "non-8/16-bit";
  return std::string(bits) + " " + std::to_string(m.channels()) + "-channel";
}

// Checks the declared size of `view` against (width, height) and decodes it.
// `raw_bpp` is the raw encoding's bytes per pixel; `flags` the cv::imdecode mode.
Result<Pixels> Load(const ImageView& view, const std::string& p, std::uint32_t width,
                    std::uint32_t height, std::size_t raw_bpp, int flags) {
  Pixels px;
  px.width = width;
  const bool encoded =
      view.encoding == ImageEncoding::kPng || view.encoding == ImageEncoding::kJpeg;
  if (!encoded) {
    if (view.width_px != width) {
      return InvalidArgument(p + ".width_px", std::to_string(view.width_px) +
                                                  " != " + std::to_string(width) + " expected");
    }
    if (view.height_px != height) {
      return InvalidArgument(p + ".height_px", std::to_string(view.height_px) +
                                                   " != " + std::to_string(height) + " expected");
    }
    const std::uint64_t expected = std::uint64_t{width} * height * raw_bpp;
    if (view.data.size() != expected) {
      return InvalidArgument(p + ".data", "data: " + std::to_string(view.data.size()) +
                                              " bytes, expected width*height*" +
                                              std::to_string(raw_bpp) + " = " +
                                              std::to_string(expected));
    }
    px.raw = view.data.data();
    px.bytes_per_pixel = raw_bpp;
    return px;
  }
  io_internal::ImageSize sniffed;
  if (!io_internal::SniffImageSize(view.data, sniffed)) {
    return InvalidArgument(
        p + ".data", "not a PNG or JPEG image (" + std::to_string(view.data.size()) + " bytes)");
  }
  if (sniffed.width != width || sniffed.height != height) {
    return InvalidArgument(p + (sniffed.width != width ? ".width_px" : ".height_px"),
                           "image is " + std::to_string(sniffed.width) + "x" +
                               std::to_string(sniffed.height) + ", expected " +
                               std::to_string(width) + "x" + std::to_string(height));
  }
  try {
    const cv::Mat buffer(1, static_cast<int>(view.data.size()), CV_8UC1,
                         const_cast<char*>(view.data.data()));  // imdecode only reads it
    px.decoded = cv::imdecode(buffer, flags);
  } catch (const cv::Exception&) {
    px.decoded.release();
  }
  if (px.decoded.empty()) return InvalidArgument(p + ".data", "undecodable image");
  if (px.decoded.cols != static_cast<int>(width) || px.decoded.rows != static_cast<int>(height)) {
    return InvalidArgument(p + ".width_px", "decoded image is " + std::to_string(px.decoded.cols) +
                                                "x" + std::to_string(px.decoded.rows) +
                                                ", expected " + std::to_string(width) + "x" +
                                                std::to_string(height));
  }
  return px;
}

MaybeError CheckIntrinsics(const PinholeIntrinsics& k, const std::string& p,
                           const DecodeLimits& limits) {
  if (k.width_px == 0) return InvalidArgument(p + ".width_px", "must be > 0");
  if (k.height_px == 0) return InvalidArgument(p + ".height_px", "must be > 0");
  if (MaybeError e = CheckDeclaredPixels(k.width_px, k.height_px, limits, p)) return e;
  if (std::uint64_t{k.width_px} * k.height_px > kMaxPixels) {
    return InvalidArgument(p + ".width_px",
                           "width*height exceeds " + std::to_string(kMaxPixels) + " pixels");
  }
  if (!std::isfinite(k.fx_px) || k.fx_px <= 0)
    return InvalidArgument(p + ".fx_px", "must be finite and > 0");
  if (!std::isfinite(k.fy_px) || k.fy_px <= 0)
    return InvalidArgument(p + ".fy_px", "must be finite and > 0");
  if (!std::isfinite(k.cx_px)) return InvalidArgument(p + ".cx_px", "must be finite");
  if (!std::isfinite(k.cy_px)) return InvalidArgument(p + ".cy_px", "must be finite");
  return std::nullopt;
}

}  // namespace

Result<RgbdImages> DecodeRgbd(const ImageView& depth, const ImageView* color,
                              const PinholeIntrinsics& intrinsics, const std::string& field_prefix,
                              const DecodeLimits& limits) {
  const std::string& p = field_prefix;
  if (MaybeError e = CheckIntrinsics(intrinsics, p + ".intrinsics", limits)) return *e;
  const std::uint32_t w = intrinsics.width_px, h = intrinsics.height_px;
  if (depth.encoding != ImageEncoding::kDepthU16 && depth.encoding != ImageEncoding::kDepthF32 &&
      depth.encoding != ImageEncoding::kPng) {
    return InvalidArgument(p + ".depth.encoding", "depth must be raw uint16, raw float32 or PNG");
  }
  const bool float_depth = depth.encoding == ImageEncoding::kDepthF32;
  if (!float_depth && (!std::isfinite(depth.depth_scale_m) || depth.depth_scale_m <= 0)) {
    return InvalidArgument(p + ".depth.depth_scale_m", "must be finite and > 0");
  }
  // Per pixel: a decoded PNG depth (2), metres (4), a decoded colour image and
  // its RGB copy (3 + 3), and the point BackProjectRgbd makes of it.
  const std::uint64_t per_pixel = 2 + 4 + (color != nullptr ? 6 : 0) + kDecodedBytesPerPoint;
  if (MaybeError e = AdmitDecode(std::uint64_t{w} * h * per_pixel, limits)) return *e;
  Result<Pixels> d = Load(depth, p + ".depth", w, h, float_depth ? 4 : 2, cv::IMREAD_UNCHANGED);
  if (!d.ok()) return d.error();
  if (!d->decoded.empty() && d->decoded.type() != CV_16UC1) {
    return InvalidArgument(p + ".depth.data",
                           "PNG depth must be 16-bit single-channel, got " + Describe(d->decoded));
  }
  Result<Pixels> c = Error{};
  if (color != nullptr) {
    if (color->encoding != ImageEncoding::kRgb8 && color->encoding != ImageEncoding::kPng &&
        color->encoding != ImageEncoding::kJpeg) {
      return InvalidArgument(p + ".color.encoding", "colour must be raw rgb8, PNG or JPEG");
    }
    c = Load(*color, p + ".color", w, h, 3, cv::IMREAD_COLOR);
    if (!c.ok()) return c.error();
  }

  RgbdImages out;
  out.intrinsics = intrinsics;
  out.depth.width_px = w;
  out.depth.height_px = h;
  out.depth.depth_m.resize(std::size_t{w} * h);
  float* z = out.depth.depth_m.data();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::uint32_t v = 0; v < h; ++v) {
    const char* row = d->Row(v);
    for (std::uint32_t u = 0; u < w; ++u, ++z) {
      if (float_depth) {
        const float m = io_internal::LoadLittle<float>(row + 4 * std::size_t{u});
        *z = (m > 0 && std::isfinite(m)) ? m : nan;
      } else {
        const std::uint16_t raw = io_internal::LoadLittle<std::uint16_t>(row + 2 * std::size_t{u});
        *z = raw == 0 ? nan : static_cast<float>(raw * depth.depth_scale_m);
      }
    }
  }
  if (color != nullptr) {
    const bool bgr = !c->decoded.empty();  // OpenCV decodes to BGR
    ColorImage img;
    img.width_px = w;
    img.height_px = h;
    img.rgb.assign(std::size_t{w} * h * 3, 0);
    std::uint8_t* dst = img.rgb.data();
    for (std::uint32_t v = 0; v < h; ++v) {
      const auto* row = reinterpret_cast<const std::uint8_t*>(c->Row(v));
      for (std::uint32_t u = 0; u < w; ++u, row += 3, dst += 3) {
        dst[0] = bgr ? row[2] : row[0];
        dst[1] = row[1];
        dst[2] = bgr ? row[0] : row[2];
      }
    }
    out.color = std::move(img);
  }
  return out;
}

PointCloud BackProjectRgbd(const RgbdImages& images) {
  const PinholeIntrinsics& k = images.intrinsics;
  PointCloud cloud;
  cloud.width = k.width_px;
  cloud.height = k.height_px;
  cloud.points.resize(std::size_t{k.width_px} * k.height_px);
  std::vector<double> x_per_z(k.width_px);
  for (std::uint32_t u = 0; u < k.width_px; ++u) x_per_z[u] = (u - k.cx_px) / k.fx_px;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::size_t i = 0;
  for (std::uint32_t v = 0; v < k.height_px; ++v) {
    const double y_per_z = (v - k.cy_px) / k.fy_px;
    for (std::uint32_t u = 0; u < k.width_px; ++u, ++i) {
      const double z = images.depth.depth_m[i];
      cloud.points[i] =
          (z > 0 && std::isfinite(z))
              ? Eigen::Vector3f(static_cast<float>(x_per_z[u] * z), static_cast<float>(y_per_z * z),
                                static_cast<float>(z))
              : Eigen::Vector3f(nan, nan, nan);
    }
  }
  if (images.color) {
    cloud.colors.resize(cloud.points.size());
    const std::uint8_t* rgb = images.color->rgb.data();
    for (std::size_t j = 0; j < cloud.colors.size(); ++j, rgb += 3) {
      cloud.colors[j] = Rgb{rgb[0], rgb[1], rgb[2]};
    }
  }
  return cloud;
}

Result<PointCloud> RgbdToCloud(const ImageView& depth, const ImageView* color,
                               const PinholeIntrinsics& intrinsics, const std::string& field_prefix,
                               const DecodeLimits& limits) {
  Result<RgbdImages> images = DecodeRgbd(depth, color, intrinsics, field_prefix, limits);
  if (!images.ok()) return images.error();
  return BackProjectRgbd(*images);
}

}  // namespace graspd

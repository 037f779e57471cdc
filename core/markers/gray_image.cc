// DecodeGrayImage: header size check, then OpenCV's decoder.
#include "core/markers/gray_image.h"

#include <cstring>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/io/image_header.h"

namespace graspd {
namespace {

// 8k x 8k: far above any camera we track markers in, low enough that a wrong
// header cannot make us allocate gigabytes.
constexpr std::uint64_t kMaxPixels = std::uint64_t{1} << 26;

}  // namespace

Result<GrayImage> DecodeGrayImage(std::string_view bytes, const std::string& field) {
  if (bytes.empty()) return InvalidArgument(field, "empty image bytes");
  io_internal::ImageSize size;
  if (!io_internal::SniffImageSize(bytes, size)) {
    return InvalidArgument(field, "not a PNG or JPEG image (or its header is cut short)");
  }
  if (size.width == 0 || size.height == 0) {
    return InvalidArgument(field, "zero-size image (" + std::to_string(size.width) + "x" +
                                      std::to_string(size.height) + ")");
  }
  if (std::uint64_t{size.width} * size.height > kMaxPixels) {
    return InvalidArgument(field, "image of " + std::to_string(size.width) + "x" +
                                      std::to_string(size.height) + " pixels exceeds 2^26 pixels");
  }
  cv::Mat decoded;
  try {
    const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8UC1,
                         const_cast<char*>(bytes.data()));
    decoded = cv::imdecode(buffer, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& e) {
    return InvalidArgument(field, std::string("image does not decode: ") + e.what());
  }
  if (decoded.empty() || decoded.type() != CV_8UC1) {
    return InvalidArgument(field, "image does not decode");
  }
  if (static_cast<std::uint32_t>(decoded.cols) != size.width ||
      static_cast<std::uint32_t>(decoded.rows) != size.height) {
    return InvalidArgument(field, "decoded size differs from the header's");
  }
  GrayImage image;
  image.width_px = size.width;
  image.height_px = size.height;
  image.pixels.resize(std::size_t{size.width} * size.height);
  for (int v = 0; v < decoded.rows; ++v) {
    std::memcpy(image.pixels.data() + std::size_t(v) * size.width, decoded.ptr(v), size.width);
  }
  return image;
}

}  // namespace graspd

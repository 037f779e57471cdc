#include "core/io/image_header.h"

#include <cstring>

#include "core/io/byte_order.h"

namespace graspd::io_internal {
namespace {

std::uint32_t Big16(const char* p) { return LoadBig<std::uint16_t>(p); }

bool SniffPng(std::string_view b, ImageSize& size) {
  static constexpr char kSignature[] = "\x89PNG\r\n\x1a\n";
  if (b.size() < 24 || std::memcmp(b.data(), kSignature, 8) != 0) return false;
  if (std::memcmp(b.data() + 12, "IHDR", 4) != 0) return false;
  size.width = LoadBig<std::uint32_t>(b.data() + 16);
  size.height = LoadBig<std::uint32_t>(b.data() + 20);
  return true;
}

bool IsStartOfFrame(unsigned char marker) {
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

bool SniffJpeg(std::string_view b, ImageSize& size) {
  if (b.size() < 4 || static_cast<unsigned char>(b[0]) != 0xFF ||
      static_cast<unsigned char>(b[1]) != 0xD8) {
    return false;
  }
  std::size_t pos = 2;
  while (pos + 4 <= b.size()) {
    if (static_cast<unsigned char>(b[pos]) != 0xFF) return false;
    const auto marker = static_cast<unsigned char>(b[pos + 1]);
    if (marker == 0xFF) {  // fill byte
      ++pos;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) {  // no length field
      pos += 2;
      continue;
    }
    const std::size_t length = Big16(b.data() + pos + 2);
    if (IsStartOfFrame(marker)) {
      if (length < 7 || pos + 9 > b.size()) return false;
      size.height = Big16(b.data() + pos + 5);
      size.width = Big16(b.data() + pos + 7);
      return true;
    }
    if (length < 2) return false;
    pos += 2 + length;
  }
  return false;
}

}  // namespace

bool SniffImageSize(std::string_view bytes, ImageSize& size) {
  return SniffPng(bytes, size) || SniffJpeg(bytes, size);
}

}  // namespace graspd::io_internal

#pragma once
// Unaligned loads and stores of scalars in little- or big-endian byte order.
// Internal to core/io.

#include <bit>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace graspd::io_internal {

static_assert(std::endian::native == std::endian::little, "graspd assumes a little-endian host");

template <typename T>
T ByteSwapped(T v) {
  static_assert(std::is_trivially_copyable_v<T>);
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T) / 2; ++i) {
    const unsigned char t = b[i];
    b[i] = b[sizeof(T) - 1 - i];
    b[sizeof(T) - 1 - i] = t;
  }
  std::memcpy(&v, b, sizeof(T));
  return v;
}

template <typename T>
T LoadLittle(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

template <typename T>
T LoadBig(const char* p) {
  return ByteSwapped(LoadLittle<T>(p));
}

template <typename T>
void StoreLittle(char* p, T v) {
  std::memcpy(p, &v, sizeof(T));
}

}  // namespace graspd::io_internal

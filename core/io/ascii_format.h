#pragma once
// Appending numbers to text output without iostreams: floats in their
// shortest form that reads back to the same value. Internal to core/io.

#include <charconv>
#include <cmath>
#include <string>
#include <type_traits>

namespace graspd::io_internal {

template <typename T>
void AppendNumber(std::string& out, T value) {
  if constexpr (std::is_floating_point_v<T>) {
    if (std::isnan(value)) {
      out += "nan";  // what PCL writes and every reader accepts
      return;
    }
  }
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

}  // namespace graspd::io_internal

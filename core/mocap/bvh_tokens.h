#pragma once
// Whitespace-separated tokens of a BVH text with their line numbers, read
// lazily so a huge MOTION block never becomes a token array. Internal to
// core/mocap.

#include <cstddef>
#include <string>
#include <string_view>

namespace graspd::mocap_internal {

struct BvhToken {
  std::string_view text;  // empty at the end of the input
  std::size_t line = 0;   // 1-based
};

class BvhTokens {
 public:
  explicit BvhTokens(std::string_view bytes) : bytes_(bytes) {}

  BvhToken Next();
  BvhToken Peek();
  std::size_t line() const { return line_; }
  std::size_t bytes_left() const { return bytes_.size() - pos_; }

 private:
  void SkipSpace();
  std::string_view bytes_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

// A finite double spelled by the whole of `text`; false otherwise.
bool ParseDouble(std::string_view text, double& value);

}  // namespace graspd::mocap_internal

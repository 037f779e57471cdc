// BvhTokens and ParseDouble (std::from_chars: locale-independent, no
// allocation, and fast enough for 10^5-value MOTION blocks).
#include "core/mocap/bvh_tokens.h"

#include <charconv>
#include <cmath>

namespace graspd::mocap_internal {
namespace {

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

}  // namespace

void BvhTokens::SkipSpace() {
  while (pos_ < bytes_.size() && IsSpace(bytes_[pos_])) {
    if (bytes_[pos_] == '\n') ++line_;
    ++pos_;
  }
}

BvhToken BvhTokens::Peek() {
  SkipSpace();
  std::size_t end = pos_;
  while (end < bytes_.size() && !IsSpace(bytes_[end])) ++end;
  return {bytes_.substr(pos_, end - pos_), line_};
}

BvhToken BvhTokens::Next() {
  const BvhToken token = Peek();
  pos_ += token.text.size();
  return token;
}

bool ParseDouble(std::string_view text, double& value) {
  if (text.empty()) return false;
  // from_chars rejects a leading '+', which some exporters write.
  if (text.front() == '+') text.remove_prefix(1);
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

}  // namespace graspd::mocap_internal

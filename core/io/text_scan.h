#pragma once
// Line and token scanning and locale-independent number parsing for the ASCII
// formats. No allocation, no iostreams. Internal to core/io.

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

namespace graspd::io_internal {

inline bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Walks `text` line by line; lines exclude the '\n' and a trailing '\r'.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}

  bool Next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++line_number_;
    return true;
  }
  // Offset of the first byte after the line last returned.
  std::size_t position() const { return pos_; }
  std::size_t line_number() const { return line_number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_number_ = 0;
};

// Pops the next whitespace-separated token from `rest`; false when none is left.
inline bool NextToken(std::string_view& rest, std::string_view& token) {
  std::size_t i = 0;
  while (i < rest.size() && (IsBlank(rest[i]) || rest[i] == '\n')) ++i;
  if (i == rest.size()) {
    rest = {};
    return false;
  }
  std::size_t j = i;
  while (j < rest.size() && !IsBlank(rest[j]) && rest[j] != '\n') ++j;
  token = rest.substr(i, j - i);
  rest.remove_prefix(j);
  return true;
}

// Whole-token parses; false unless every character of `token` was consumed.
template <typename T>
bool ParseNumber(std::string_view token, T& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  if constexpr (std::is_same_v<T, float>) {
    // Tiny or huge values are legal in files (packed rgb floats are often
    // subnormal); from_chars<float> reports them as out of range instead.
    if (ec == std::errc::result_out_of_range && ptr == end) {
      double wide = 0;
      const auto [wide_ptr, wide_ec] = std::from_chars(token.data(), end, wide);
      value = static_cast<float>(wide);
      return wide_ec == std::errc() && wide_ptr == end;
    }
  }
  return ec == std::errc() && ptr == end;
}

// Short, printable rendering of untrusted text for error messages.
inline std::string Quoted(std::string_view text) {
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    out.push_back(c >= 32 && c < 127 ? static_cast<char>(c) : '?');
  }
  if (text.size() > 40) out += "...";
  return out + "'";
}

}  // namespace graspd::io_internal

#pragma once
// Sequential readers over a PLY body, one per encoding, with the same
// interface so the element walker is written once. Every read is bounds
// checked; a failed read leaves a reason in error(). Internal to core/io.

#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/byte_order.h"
#include "core/io/ply_header.h"
#include "core/io/text_scan.h"

namespace graspd::io_internal {

class PlyAsciiSource {
 public:
  explicit PlyAsciiSource(std::string_view body) : body_(body), rest_(body) {}

  bool Scalar(PlyScalar type, double& value) {
    std::string_view token;
    if (!Next(token)) return false;
    bool ok;
    if (type == PlyScalar::kFloat32) {
      float f = 0;  // parsed as float so the value rounds exactly as a float writer meant
      ok = ParseNumber(token, f);
      value = f;
    } else {
      ok = ParseNumber(token, value);
    }
    if (!ok) error_ = "bad number " + Quoted(token);
    return ok;
  }
  bool Skip(PlyScalar /*type*/, std::uint64_t n) {
    std::string_view token;
    for (std::uint64_t i = 0; i < n; ++i) {
      if (!Next(token)) return false;
    }
    return true;
  }
  bool ListCount(PlyScalar /*type*/, std::uint64_t& n) {
    std::string_view token;
    if (!Next(token)) return false;
    if (!ParseNumber(token, n)) {
      error_ = "bad list count " + Quoted(token);
      return false;
    }
    return true;
  }
  // Instances of `e` that can still fit: each value needs a character and a blank.
  std::uint64_t Fits(const PlyElement& e) const {
    const std::size_t values = e.properties.size();
    return values == 0 ? ~std::uint64_t{0} : (rest_.size() + 1) / (2 * values);
  }
  // Skips `n` instances of a list-free element; n <= Fits(e).
  bool SkipFixed(const PlyElement& e, std::uint64_t n) {
    return Skip(PlyScalar::kUint8, n * e.properties.size());
  }
  std::string Where() const {
    std::size_t line = 1;
    for (std::size_t i = 0; i < body_.size() - rest_.size(); ++i) line += body_[i] == '\n';
    return "body line " + std::to_string(line);
  }
  const std::string& error() const { return error_; }

 private:
  bool Next(std::string_view& token) {
    if (NextToken(rest_, token)) return true;
    error_ = "unexpected end of data";
    return false;
  }
  std::string_view body_, rest_;
  std::string error_;
};

template <bool kBigEndian>
class PlyBinarySource {
 public:
  explicit PlyBinarySource(std::string_view body) : body_(body) {}

  bool Scalar(PlyScalar type, double& value) {
    const std::size_t n = PlyScalarBytes(type);
    if (!Have(n)) return false;
    const char* p = body_.data() + pos_;
    pos_ += n;
    switch (type) {
      case PlyScalar::kInt8:
        value = static_cast<std::int8_t>(*p);
        break;
      case PlyScalar::kUint8:
        value = static_cast<std::uint8_t>(*p);
        break;
      case PlyScalar::kInt16:
        value = Load<std::int16_t>(p);
        break;
      case PlyScalar::kUint16:
        value = Load<std::uint16_t>(p);
        break;
      case PlyScalar::kInt32:
        value = Load<std::int32_t>(p);
        break;
      case PlyScalar::kUint32:
        value = Load<std::uint32_t>(p);
        break;
      case PlyScalar::kFloat32:
        value = Load<float>(p);
        break;
      case PlyScalar::kFloat64:
        value = Load<double>(p);
        break;
    }
    return true;
  }
  bool Skip(PlyScalar type, std::uint64_t n) {
    const std::size_t size = PlyScalarBytes(type);
    if (n > (body_.size() - pos_) / size) {
      error_ = "unexpected end of data";
      return false;
    }
    pos_ += static_cast<std::size_t>(n) * size;
    return true;
  }
  bool ListCount(PlyScalar type, std::uint64_t& n) {
    double v = 0;
    if (!Scalar(type, v)) return false;
    if (v < 0) {
      error_ = "negative list count";
      return false;
    }
    n = static_cast<std::uint64_t>(v);
    return true;
  }
  std::uint64_t Fits(const PlyElement& e) const {
    const std::size_t bytes = e.MinBinaryBytes();
    return bytes == 0 ? ~std::uint64_t{0} : (body_.size() - pos_) / bytes;
  }
  bool SkipFixed(const PlyElement& e, std::uint64_t n) {
    return Skip(PlyScalar::kUint8, n * e.MinBinaryBytes());
  }
  std::string Where() const { return "body byte " + std::to_string(pos_); }
  const std::string& error() const { return error_; }

 private:
  template <typename T>
  static T Load(const char* p) {
    return kBigEndian ? LoadBig<T>(p) : LoadLittle<T>(p);
  }
  bool Have(std::size_t n) {
    if (body_.size() - pos_ >= n) return true;
    error_ = "unexpected end of data";
    return false;
  }
  std::string_view body_;
  std::size_t pos_ = 0;
  std::string error_;
};

}  // namespace graspd::io_internal

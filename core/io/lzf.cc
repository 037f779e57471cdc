#include "core/io/lzf.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace graspd::io_internal {
namespace {

constexpr std::size_t kMaxLiteralRun = 32;
constexpr std::size_t kMaxDistance = 8192;  // 13 bits + 1
constexpr std::size_t kMinMatch = 3;
constexpr std::size_t kMaxMatch = 7 + 255 + 2;  // long-form length + bias
constexpr int kHashBits = 14;

std::string At(const char* what, std::size_t where) {
  return std::string(what) + " at input byte " + std::to_string(where);
}

std::uint32_t Hash3(const unsigned char* p) {
  const std::uint32_t v = (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
  return (v * 2654435761u) >> (32 - kHashBits);
}

void EmitLiterals(const unsigned char* begin, std::size_t n, std::string& out) {
  while (n > 0) {
    const std::size_t run = std::min(n, kMaxLiteralRun);
    out.push_back(static_cast<char>(run - 1));
    out.append(reinterpret_cast<const char*>(begin), run);
    begin += run;
    n -= run;
  }
}

}  // namespace

std::string LzfDecompress(std::string_view in, char* out, std::size_t out_size) {
  const auto* ip = reinterpret_cast<const unsigned char*>(in.data());
  const unsigned char* const in_end = ip + in.size();
  const auto* in_begin = ip;
  char* op = out;
  char* const out_end = out + out_size;
  while (ip < in_end) {
    const std::size_t pos = static_cast<std::size_t>(ip - in_begin);
    const unsigned ctrl = *ip++;
    const auto in_left = static_cast<std::size_t>(in_end - ip);
    const auto out_left = static_cast<std::size_t>(out_end - op);
    if (ctrl < 32) {
      const std::size_t run = ctrl + 1;
      if (in_left < run) return At("literal run past end of input", pos);
      if (out_left < run) return At("literal run past end of output", pos);
      // A fixed 32-byte copy is much faster than a variable one; the bytes it
      // writes past the run are overwritten by what follows.
      if (in_left >= kMaxLiteralRun && out_left >= kMaxLiteralRun) {
        std::memcpy(op, ip, kMaxLiteralRun);
      } else {
        std::memcpy(op, ip, run);
      }
      ip += run;
      op += run;
      continue;
    }
    std::size_t len = ctrl >> 5;
    if (len == 7) {
      if (ip >= in_end) return At("truncated back reference", pos);
      len += *ip++;
    }
    len += 2;
    if (ip >= in_end) return At("truncated back reference", pos);
    const std::size_t distance = ((ctrl & 31u) << 8) + *ip++ + 1;
    if (distance > static_cast<std::size_t>(op - out)) {
      return At("back reference before start of output", pos);
    }
    if (out_left < len) return At("back reference past end of output", pos);
    const char* ref = op - distance;
    if (distance >= 16 && out_left >= len + 16) {
      // Each 16-byte block reads only bytes already written.
      for (std::size_t i = 0; i < len; i += 16) std::memcpy(op + i, ref + i, 16);
      op += len;
    } else if (distance >= len) {
      std::memcpy(op, ref, len);
      op += len;
    } else {
      // Overlapping: the output repeats with period `distance`. Copying from
      // `ref` blocks of op - ref bytes (a growing multiple of the period)
      // keeps that period and needs only log(len / distance) copies.
      char* const end = op + len;
      while (op < end) {
        const auto chunk =
            std::min(static_cast<std::size_t>(op - ref), static_cast<std::size_t>(end - op));
        std::memcpy(op, ref, chunk);
        op += chunk;
      }
    }
  }
  if (op != out_end) {
    return "decompressed " + std::to_string(op - out) + " bytes, expected " +
           std::to_string(out_size);
  }
  return {};
}

std::string LzfCompress(std::string_view in) {
  const auto* data = reinterpret_cast<const unsigned char*>(in.data());
  const std::size_t n = in.size();
  std::string out;
  out.reserve(n + n / kMaxLiteralRun + 1);
  // Positions are stored + 1 so that 0 means "empty slot".
  std::vector<std::uint32_t> table(std::size_t{1} << kHashBits, 0);
  std::size_t literal_start = 0;
  std::size_t ip = 0;
  while (ip + kMinMatch <= n) {
    const std::uint32_t h = Hash3(data + ip);
    const std::size_t candidate = table[h];
    table[h] = static_cast<std::uint32_t>(ip + 1);
    if (candidate == 0 || ip - (candidate - 1) > kMaxDistance ||
        std::memcmp(data + candidate - 1, data + ip, kMinMatch) != 0) {
      ++ip;
      continue;
    }
    const std::size_t ref = candidate - 1;
    const std::size_t max_len = std::min(kMaxMatch, n - ip);
    std::size_t len = kMinMatch;
    while (len < max_len && data[ref + len] == data[ip + len]) ++len;
    EmitLiterals(data + literal_start, ip - literal_start, out);
    const std::size_t distance = ip - ref - 1;
    const std::size_t code_len = len - 2;
    if (code_len < 7) {
      out.push_back(static_cast<char>((code_len << 5) | (distance >> 8)));
    } else {
      out.push_back(static_cast<char>((7u << 5) | (distance >> 8)));
      out.push_back(static_cast<char>(code_len - 7));
    }
    out.push_back(static_cast<char>(distance & 0xff));
    ip += len;
    literal_start = ip;
  }
  EmitLiterals(data + literal_start, n - literal_start, out);
  return out;
}

}  // namespace graspd::io_internal

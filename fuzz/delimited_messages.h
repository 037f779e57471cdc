#pragma once
// Fuzz input as a stream of messages: each one's bytes preceded by its length
// as a protobuf varint (protobuf's delimited format; fuzz/make_corpus.py
// writes the seeds so). For targets that take a whole client stream.

#include <cstdint>
#include <string_view>

namespace graspd::fuzz {

// Takes the next message body off `in`; false at the end or on a length that
// is malformed or runs past the input.
inline bool NextDelimitedMessage(std::string_view& in, std::string_view& body) {
  std::uint64_t length = 0;
  for (int shift = 0; shift < 35; shift += 7) {
    if (in.empty()) return false;
    const auto byte = static_cast<std::uint8_t>(in.front());
    in.remove_prefix(1);
    length |= std::uint64_t{byte & 0x7Fu} << shift;
    if ((byte & 0x80u) == 0) {
      if (length > in.size()) return false;
      body = in.substr(0, length);
      in.remove_prefix(length);
      return true;
    }
  }
  return false;
}

}  // namespace graspd::fuzz

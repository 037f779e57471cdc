#pragma once
// LZF (the liblzf stream format PCD's binary_compressed uses), written from the
// format description. Internal to core/io.
//
// A stream is a sequence of runs, each introduced by a control byte c:
//   c < 32: c + 1 literal bytes follow;
//   else:   a back reference of length (c >> 5) + 2 (if c >> 5 == 7, a further
//           byte is added to the length) at distance ((c & 31) << 8) + next + 1.

#include <cstddef>
#include <string>
#include <string_view>

namespace graspd::io_internal {

// Decompresses `in` into exactly `out_size` bytes at `out`. Every run is
// checked against both buffers; returns an empty string on success, else why
// it failed (e.g. "back reference before start of output at input byte 17").
std::string LzfDecompress(std::string_view in, char* out, std::size_t out_size);

// Compresses `in` (greedy, one hash probe per position): fast rather than
// tight. Incompressible input grows by one byte per 32.
std::string LzfCompress(std::string_view in);

}  // namespace graspd::io_internal

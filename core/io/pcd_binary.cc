// PCD "binary" (array of point records) and "binary_compressed" (LZF over the
// fields laid out one after another) bodies.
#include <cstdint>
#include <cstring>
#include <memory>

#include "core/io/byte_order.h"
#include "core/io/lzf.h"
#include "core/io/pcd_body.h"

namespace graspd::io_internal {
namespace {

// Where one field's values lie: the first one and the distance between two.
struct Column {
  const char* first = nullptr;
  std::size_t stride = 0;
};

void ReadCoordinate(const Column& c, const PcdField& f, int axis, std::size_t n,
                    std::vector<Eigen::Vector3f>& out) {
  const char* p = c.first;
  if (f.size_bytes == 4) {
    for (std::size_t i = 0; i < n; ++i, p += c.stride) out[i][axis] = LoadLittle<float>(p);
  } else {
    for (std::size_t i = 0; i < n; ++i, p += c.stride) {
      out[i][axis] = static_cast<float>(LoadLittle<double>(p));
    }
  }
}

void ReadColors(const Column& c, std::size_t n, std::vector<Rgb>& out) {
  const char* p = c.first;
  for (std::size_t i = 0; i < n; ++i, p += c.stride)
    out[i] = UnpackRgb(LoadLittle<std::uint32_t>(p));
}

// Fills the selected parts of the cloud; `column(i)` locates header field i.
template <typename ColumnOf>
PointCloud FillFromColumns(const PcdHeader& header, const PcdSelection& s, ColumnOf column) {
  PointCloud cloud = AllocatePcdCloud(header, s);
  const std::size_t n = header.points;
  for (int k = 0; k < 3; ++k)
    ReadCoordinate(column(s.xyz[k]), header.fields[s.xyz[k]], k, n, cloud.points);
  if (s.rgb >= 0) ReadColors(column(s.rgb), n, cloud.colors);
  if (s.has_normals()) {
    for (int k = 0; k < 3; ++k) {
      ReadCoordinate(column(s.normal[k]), header.fields[s.normal[k]], k, n, cloud.normals);
    }
  }
  return cloud;
}

}  // namespace

Result<PointCloud> DecodePcdBinary(std::string_view body, const PcdHeader& header,
                                   const PcdSelection& selection, const std::string& field) {
  if (header.points > body.size() / header.point_bytes) {
    return InvalidArgument(
        field, "binary data (line " + std::to_string(header.data_line + 1) +
                   " on): " + std::to_string(body.size()) +
                   " bytes, expected POINTS * point size = " + std::to_string(header.points) +
                   " * " + std::to_string(header.point_bytes));
  }
  return FillFromColumns(header, selection, [&](int i) {
    return Column{body.data() + header.fields[i].offset_bytes, header.point_bytes};
  });
}

Result<PointCloud> DecodePcdCompressed(std::string_view body, const PcdHeader& header,
                                       const PcdSelection& selection, const std::string& field) {
  if (body.size() < 8) {
    return InvalidArgument(field, "binary_compressed data: " + std::to_string(body.size()) +
                                      " bytes, too short for its two size words");
  }
  const std::uint32_t compressed = LoadLittle<std::uint32_t>(body.data());
  const std::uint32_t uncompressed = LoadLittle<std::uint32_t>(body.data() + 4);
  const std::string_view payload = body.substr(8);
  if (compressed > payload.size()) {
    return InvalidArgument(field, "binary_compressed data: compressed size " +
                                      std::to_string(compressed) + " exceeds the " +
                                      std::to_string(payload.size()) + " bytes present");
  }
  // Compare in 64 bits: POINTS * point size may not fit the 32-bit size word.
  const std::uint64_t expected = header.points > 0xffffffffu
                                     ? ~std::uint64_t{0}
                                     : std::uint64_t{header.points} * header.point_bytes;
  if (uncompressed != expected) {
    return InvalidArgument(field, "binary_compressed data: uncompressed size " +
                                      std::to_string(uncompressed) +
                                      " != POINTS * point size = " + std::to_string(header.points) +
                                      " * " + std::to_string(header.point_bytes));
  }
  // LZF turns 3 input bytes into at most 264: a larger claim is corrupt, and
  // rejecting it first bounds the allocation by the input size.
  if (std::uint64_t{uncompressed} > std::uint64_t{compressed} * 88) {
    return InvalidArgument(field, "binary_compressed data: " + std::to_string(compressed) +
                                      " compressed bytes cannot hold " +
                                      std::to_string(uncompressed));
  }
  auto soa = std::make_unique_for_overwrite<char[]>(uncompressed == 0 ? 1 : uncompressed);
  const std::string why = LzfDecompress(payload.substr(0, compressed), soa.get(), uncompressed);
  if (!why.empty()) return InvalidArgument(field, "binary_compressed data: LZF: " + why);
  // Decompressed, each field's values for all points follow one another.
  return FillFromColumns(header, selection, [&](int i) {
    const PcdField& f = header.fields[i];
    return Column{soa.get() + header.points * f.offset_bytes, f.bytes()};
  });
}

}  // namespace graspd::io_internal

// WritePcd: x y z [rgb] [normal_x normal_y normal_z], all 4-byte fields.
// Packed colour is a uint32 in every encoding.
#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/io/ascii_format.h"
#include "core/io/byte_order.h"
#include "core/io/cloud_file.h"
#include "core/io/lzf.h"

namespace graspd {
namespace {

using io_internal::AppendNumber;
using io_internal::StoreLittle;

std::uint32_t PackRgb(const Rgb& c) {
  return (std::uint32_t{c.r} << 16) | (std::uint32_t{c.g} << 8) | c.b;
}

bool WritesColors(const PointCloud& c) { return c.has_colors() && c.colors.size() == c.size(); }
bool WritesNormals(const PointCloud& c) { return c.has_normals() && c.normals.size() == c.size(); }

std::string Header(const PointCloud& cloud, PcdEncoding encoding) {
  const bool organized = cloud.IsConsistent();
  const bool colors = WritesColors(cloud);
  const bool normals = WritesNormals(cloud);
  const std::size_t fields = 3 + (colors ? 1 : 0) + (normals ? 3 : 0);
  auto repeat = [&](const char* item) {
    std::string s;
    for (std::size_t i = 0; i < fields; ++i) s += std::string(" ") + item;
    return s;
  };
  std::string h = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z";
  // rgb is declared U (uint32 0x00RRGGBB), as PCL's own writer declares it.
  if (colors) h += " rgb";
  if (normals) h += " normal_x normal_y normal_z";
  h += "\nSIZE" + repeat("4") + "\nTYPE F F F";
  if (colors) h += " U";
  if (normals) h += " F F F";
  h += "\nCOUNT" + repeat("1");
  h += "\nWIDTH " + std::to_string(organized ? cloud.width : cloud.size());
  h += "\nHEIGHT " + std::to_string(organized ? cloud.height : 1);
  h += "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(cloud.size()) + "\nDATA ";
  h += encoding == PcdEncoding::kAscii    ? "ascii\n"
       : encoding == PcdEncoding::kBinary ? "binary\n"
                                          : "binary_compressed\n";
  return h;
}

// The 4-byte values of field `f` for point i, in header order.
struct FieldValues {
  const PointCloud& cloud;
  bool colors, normals;
  std::size_t count() const { return 3 + (colors ? 1 : 0) + (normals ? 3 : 0); }
  std::uint32_t Bits(std::size_t f, std::size_t i) const {
    if (f < 3) return std::bit_cast<std::uint32_t>(cloud.points[i][static_cast<int>(f)]);
    if (colors && f == 3) return PackRgb(cloud.colors[i]);
    return std::bit_cast<std::uint32_t>(cloud.normals[i][static_cast<int>(f - (colors ? 4 : 3))]);
  }
};

void AppendAscii(const FieldValues& v, std::string& out) {
  const std::size_t n = v.cloud.size();
  out.reserve(out.size() + n * v.count() * 12);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t f = 0; f < v.count(); ++f) {
      if (f > 0) out.push_back(' ');
      const std::uint32_t bits = v.Bits(f, i);
      if (v.colors && f == 3) {
        AppendNumber(out, bits);
      } else {
        AppendNumber(out, std::bit_cast<float>(bits));
      }
    }
    out.push_back('\n');
  }
}

void AppendBinary(const FieldValues& v, std::string& out) {
  const std::size_t n = v.cloud.size(), fields = v.count();
  const std::size_t start = out.size();
  out.resize(start + n * fields * 4);
  char* p = out.data() + start;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t f = 0; f < fields; ++f, p += 4) StoreLittle(p, v.Bits(f, i));
  }
}

void AppendCompressed(const FieldValues& v, std::string& out) {
  const std::size_t n = v.cloud.size(), fields = v.count();
  std::string soa(n * fields * 4, '\0');
  char* p = soa.data();
  for (std::size_t f = 0; f < fields; ++f) {
    for (std::size_t i = 0; i < n; ++i, p += 4) StoreLittle(p, v.Bits(f, i));
  }
  const std::string packed = io_internal::LzfCompress(soa);
  char sizes[8];
  StoreLittle(sizes, static_cast<std::uint32_t>(packed.size()));
  StoreLittle(sizes + 4, static_cast<std::uint32_t>(soa.size()));
  out.append(sizes, 8);
  out += packed;
}

}  // namespace

std::string WritePcd(const PointCloud& cloud, PcdEncoding encoding) {
  std::string out = Header(cloud, encoding);
  const FieldValues values{cloud, WritesColors(cloud), WritesNormals(cloud)};
  switch (encoding) {
    case PcdEncoding::kAscii:
      AppendAscii(values, out);
      break;
    case PcdEncoding::kBinary:
      AppendBinary(values, out);
      break;
    case PcdEncoding::kBinaryCompressed:
      AppendCompressed(values, out);
      break;
  }
  return out;
}

}  // namespace graspd

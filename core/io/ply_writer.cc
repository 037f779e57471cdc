// WritePly: one "vertex" element, float x y z [uchar red green blue] [float nx ny nz].
#include <cstdint>

#include "core/io/ascii_format.h"
#include "core/io/byte_order.h"
#include "core/io/cloud_file.h"

namespace graspd {
namespace {

using io_internal::AppendNumber;
using io_internal::StoreLittle;

std::string Header(const PointCloud& cloud, PlyEncoding encoding, bool colors, bool normals) {
  std::string h = "ply\nformat ";
  h += encoding == PlyEncoding::kAscii ? "ascii" : "binary_little_endian";
  h += " 1.0\ncomment written by graspd\nelement vertex " + std::to_string(cloud.size()) +
       "\nproperty float x\nproperty float y\nproperty float z\n";
  if (colors) h += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (normals) h += "property float nx\nproperty float ny\nproperty float nz\n";
  return h + "end_header\n";
}

}  // namespace

std::string WritePly(const PointCloud& cloud, PlyEncoding encoding) {
  const std::size_t n = cloud.size();
  const bool colors = cloud.has_colors() && cloud.colors.size() == n;
  const bool normals = cloud.has_normals() && cloud.normals.size() == n;
  std::string out = Header(cloud, encoding, colors, normals);
  if (encoding == PlyEncoding::kAscii) {
    out.reserve(out.size() + n * 48);
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) {
        if (k > 0) out.push_back(' ');
        AppendNumber(out, cloud.points[i][k]);
      }
      if (colors) {
        for (const std::uint8_t c : {cloud.colors[i].r, cloud.colors[i].g, cloud.colors[i].b}) {
          out.push_back(' ');
          AppendNumber(out, static_cast<unsigned>(c));
        }
      }
      if (normals) {
        for (int k = 0; k < 3; ++k) {
          out.push_back(' ');
          AppendNumber(out, cloud.normals[i][k]);
        }
      }
      out.push_back('\n');
    }
    return out;
  }
  const std::size_t record = 12 + (colors ? 3 : 0) + (normals ? 12 : 0);
  const std::size_t start = out.size();
  out.resize(start + n * record);
  char* p = out.data() + start;
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k, p += 4) StoreLittle(p, cloud.points[i][k]);
    if (colors) {
      *p++ = static_cast<char>(cloud.colors[i].r);
      *p++ = static_cast<char>(cloud.colors[i].g);
      *p++ = static_cast<char>(cloud.colors[i].b);
    }
    if (normals) {
      for (int k = 0; k < 3; ++k, p += 4) StoreLittle(p, cloud.normals[i][k]);
    }
  }
  return out;
}

}  // namespace graspd

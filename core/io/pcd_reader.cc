// ReadPcd and the field selection shared by the three PCD encodings.
#include "core/common/result.h"
#include "core/io/cloud_file.h"
#include "core/io/pcd_body.h"
#include "core/io/pcd_header.h"
#include "core/io/text_scan.h"

namespace graspd {
namespace io_internal {

Result<PcdSelection> SelectPcdFields(const PcdHeader& header, const std::string& field) {
  PcdSelection s;
  auto is_scalar_float = [&](int i) {
    return header.fields[i].type == 'F' && header.fields[i].count == 1;
  };
  const char* const axes[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    s.xyz[k] = header.Find(axes[k]);
    if (s.xyz[k] < 0) {
      return InvalidArgument(
          field, std::string("header has no '") + axes[k] + "' field; a cloud needs x, y and z");
    }
    if (!is_scalar_float(s.xyz[k])) {
      return InvalidArgument(field, std::string("header field '") + axes[k] +
                                        "' must be TYPE F (SIZE 4 or 8) with COUNT 1");
    }
  }
  for (const char* name : {"rgb", "rgba"}) {
    const int i = header.Find(name);
    if (i >= 0 && header.fields[i].size_bytes == 4 && header.fields[i].count == 1) {
      s.rgb = i;
      break;
    }
  }
  const char* const normals[3] = {"normal_x", "normal_y", "normal_z"};
  int found[3];
  bool all = true;
  for (int k = 0; k < 3; ++k) {
    found[k] = header.Find(normals[k]);
    all = all && found[k] >= 0 && is_scalar_float(found[k]);
  }
  if (all) {
    for (int k = 0; k < 3; ++k) s.normal[k] = found[k];
  }
  return s;
}

PointCloud AllocatePcdCloud(const PcdHeader& header, const PcdSelection& selection) {
  PointCloud cloud;
  cloud.width = header.width;
  cloud.height = header.height;
  cloud.points.resize(header.points);
  if (selection.rgb >= 0) cloud.colors.resize(header.points);
  if (selection.has_normals()) cloud.normals.resize(header.points);
  return cloud;
}

}  // namespace io_internal

Result<PointCloud> ReadPcd(std::string_view bytes, const std::string& field_prefix,
                           const DecodeLimits& limits) {
  using namespace io_internal;
  Result<PcdHeader> header = ParsePcdHeader(bytes, field_prefix);
  if (!header.ok()) return header.error();
  Result<PcdSelection> selection = SelectPcdFields(*header, field_prefix);
  if (!selection.ok()) return selection.error();
  // The header's POINTS decides every allocation below: check it before any.
  if (MaybeError e = CheckDeclaredPoints(header->points, limits, field_prefix)) return *e;
  const std::uint64_t per_point =
      12 + (selection->rgb >= 0 ? 3 : 0) + (selection->has_normals() ? 12 : 0) +
      (header->encoding == PcdEncoding::kBinaryCompressed ? std::uint64_t{header->point_bytes}
                                                          : 0);  // the decompressed copy
  if (MaybeError e = AdmitDecode(std::uint64_t{header->points} * per_point, limits)) return *e;
  const std::string_view body = bytes.substr(header->data_offset);
  switch (header->encoding) {
    case PcdEncoding::kAscii:
      return DecodePcdAscii(body, *header, *selection, field_prefix);
    case PcdEncoding::kBinary:
      return DecodePcdBinary(body, *header, *selection, field_prefix);
    case PcdEncoding::kBinaryCompressed:
      return DecodePcdCompressed(body, *header, *selection, field_prefix);
  }
  return InvalidArgument(field_prefix, "unknown PCD encoding");
}

}  // namespace graspd

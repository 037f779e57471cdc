#pragma once
// Decoding a PCD body once its header is known. Internal to core/io.

#include <string>
#include <string_view>

#include "core/cloud/point_cloud.h"
#include "core/common/result.h"
#include "core/io/pcd_header.h"

namespace graspd::io_internal {

// Which header fields feed the cloud; -1 = absent.
struct PcdSelection {
  int xyz[3] = {-1, -1, -1};
  int rgb = -1;  // "rgb" or "rgba", 4 bytes, packed 0x??RRGGBB
  int normal[3] = {-1, -1, -1};
  bool has_normals() const { return normal[0] >= 0; }
};

// Requires float x, y, z (COUNT 1); takes colour and normals when usable.
Result<PcdSelection> SelectPcdFields(const PcdHeader& header, const std::string& field);

// A cloud of header.points points with colour/normal storage as selected;
// contents uninitialised.
PointCloud AllocatePcdCloud(const PcdHeader& header, const PcdSelection& selection);

inline Rgb UnpackRgb(std::uint32_t packed) {
  return Rgb{static_cast<std::uint8_t>(packed >> 16), static_cast<std::uint8_t>(packed >> 8),
             static_cast<std::uint8_t>(packed)};
}

// `body` starts right after the DATA line.
Result<PointCloud> DecodePcdAscii(std::string_view body, const PcdHeader& header,
                                  const PcdSelection& selection, const std::string& field);
Result<PointCloud> DecodePcdBinary(std::string_view body, const PcdHeader& header,
                                   const PcdSelection& selection, const std::string& field);
Result<PointCloud> DecodePcdCompressed(std::string_view body, const PcdHeader& header,
                                       const PcdSelection& selection, const std::string& field);

}  // namespace graspd::io_internal

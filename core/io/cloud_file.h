#pragma once
// Reading and writing point-cloud files from memory. Readers never trust their
// input: every count, size and offset is checked against the bytes present, and
// a malformed file yields INVALID_ARGUMENT whose message says what is wrong and
// where (field "<field_prefix>" plus e.g. "header line 7: ..."). They never
// crash, hang or allocate more than a small multiple of the input size (a
// binary_compressed PCD: up to 88x); `limits` (decode_limits.h) bounds the
// declared points before anything is allocated (RESOURCE_EXHAUSTED naming the
// limit). Thread-safe (no shared state).

#include <cstdint>
#include <string>
#include <string_view>

#include "core/cloud/point_cloud.h"
#include "core/common/result.h"
#include "core/io/decode_limits.h"

namespace graspd {

enum class CloudFileFormat { kPcd, kPly };
enum class PcdEncoding { kAscii, kBinary, kBinaryCompressed };
enum class PlyEncoding { kAscii, kBinaryLittleEndian };

// PCD v0.5-v0.7 (ascii, binary, binary_compressed with LZF). Reads x y z
// (float32 or float64), colour from rgb / rgba (4 bytes of any TYPE holding
// 0x??RRGGBB; in ASCII either the integer or the float spelling) and normals
// from normal_x/normal_y/normal_z when present; other fields, of any COUNT,
// are skipped. Organized when HEIGHT > 1. VIEWPOINT is ignored. Points are
// copied bit for bit (NaN stays NaN).
Result<PointCloud> ReadPcd(std::string_view bytes, const std::string& field_prefix = "cloud_file",
                           const DecodeLimits& limits = DecodeLimits());

// PLY 1.0 (ascii, binary_little_endian, binary_big_endian). Reads the "vertex"
// element: x y z, red green blue (integer types 0-255, float types 0-1), nx ny
// nz, any scalar type; list properties and other elements (faces, before or
// after the vertices) are skipped. Always unorganized.
Result<PointCloud> ReadPly(std::string_view bytes, const std::string& field_prefix = "cloud_file",
                           const DecodeLimits& limits = DecodeLimits());

// Dispatches on `format`.
Result<PointCloud> ReadCloudFile(std::string_view bytes, CloudFileFormat format,
                                 const std::string& field_prefix = "cloud_file",
                                 const DecodeLimits& limits = DecodeLimits());

// Writers emit x y z, plus rgb (PCD: TYPE U, 0x00RRGGBB, as PCL writes it) /
// red green blue (PLY: uchar) when the cloud has colours and normals when it
// has them. Organized clouds keep WIDTH/HEIGHT in PCD. ASCII floats use the
// shortest text that reads back to the same float.
std::string WritePcd(const PointCloud& cloud, PcdEncoding encoding);
std::string WritePly(const PointCloud& cloud, PlyEncoding encoding);

// Reads a whole file from disk; INVALID_ARGUMENT (field = path) when unreadable.
Result<std::string> ReadFileToString(const std::string& path);
// Picks the format from the extension (.pcd / .ply, case-insensitive).
Result<CloudFileFormat> CloudFormatFromPath(const std::string& path);

}  // namespace graspd

// ReadCloudFile, ReadFileToString and CloudFormatFromPath.
#include "core/io/cloud_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

namespace graspd {

Result<PointCloud> ReadCloudFile(std::string_view bytes, CloudFileFormat format,
                                 const std::string& field_prefix, const DecodeLimits& limits) {
  switch (format) {
    case CloudFileFormat::kPcd:
      return ReadPcd(bytes, field_prefix, limits);
    case CloudFileFormat::kPly:
      return ReadPly(bytes, field_prefix, limits);
  }
  return InvalidArgument(field_prefix, "unknown cloud file format");
}

Result<std::string> ReadFileToString(const std::string& path) {
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) return InvalidArgument(path, "is a directory");
  std::unique_ptr<std::FILE, Closer> file(std::fopen(path.c_str(), "rb"));
  if (!file) return InvalidArgument(path, std::string("cannot open: ") + std::strerror(errno));
  std::string bytes;
  // Reserving avoids regrowing for large files; the loop below still copes
  // with pipes and files whose size changes while we read.
  if (std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec) bytes.reserve(static_cast<std::size_t>(size));
  }
  char buffer[1 << 16];
  for (;;) {
    const std::size_t n = std::fread(buffer, 1, sizeof buffer, file.get());
    bytes.append(buffer, n);
    if (n < sizeof buffer) break;
  }
  if (std::ferror(file.get())) {
    return InvalidArgument(path, std::string("cannot read: ") + std::strerror(errno));
  }
  return bytes;
}

Result<CloudFileFormat> CloudFormatFromPath(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  std::string ext;
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) {
    for (const char c : path.substr(dot + 1)) {
      ext.push_back(static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c));
    }
  }
  if (ext == "pcd") return CloudFileFormat::kPcd;
  if (ext == "ply") return CloudFileFormat::kPly;
  return InvalidArgument(path,
                         "unknown cloud file extension '" + ext + "' (expected .pcd or .ply)");
}

}  // namespace graspd

#pragma once
// A whole file's bytes, for the object-set readers (internal to sim/objects).

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace graspd::sim {

// std::nullopt when the file cannot be opened.
inline std::optional<std::string> ReadFileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace graspd::sim

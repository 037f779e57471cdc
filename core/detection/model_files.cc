// Class-name files, the [net] section of darknet .cfg files and the header of
// darknet .weights files.
#include "core/detection/model_files.h"

#include <array>
#include <charconv>
#include <cstring>
#include <fstream>
#include <string_view>

namespace graspd::detection_internal {
namespace {

Error Precondition(const std::string& field, std::string message) {
  return Error{ErrorCode::kFailedPrecondition, field, std::move(message)};
}

std::string_view Trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

bool ParsePositiveInt(std::string_view text, int& out) {
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value <= 0) return false;
  out = value;
  return true;
}

}  // namespace

Result<std::vector<std::string>> ReadClassNames(const std::string& path, const std::string& field) {
  std::ifstream in(path);
  if (!in) return Precondition(field, "cannot read class names file '" + path + "'");
  std::vector<std::string> names;
  std::size_t blank_run = 0;  // blank lines seen since the last name
  std::string line;
  while (std::getline(in, line)) {
    const std::string_view name = Trim(line);
    if (name.empty()) {
      ++blank_run;
      continue;
    }
    if (blank_run > 0 && !names.empty()) {
      return Precondition(field, "blank line before class " + std::to_string(names.size()) +
                                     " in '" + path + "' (class ids would shift)");
    }
    blank_run = 0;
    names.emplace_back(name);
  }
  if (names.empty()) return Precondition(field, "no class names in '" + path + "'");
  return names;
}

Result<DarknetInputSize> ReadDarknetInputSize(const std::string& path, const std::string& field) {
  std::ifstream in(path);
  if (!in) return Precondition(field, "cannot read darknet config '" + path + "'");
  DarknetInputSize size;
  bool in_net = false;
  std::string line;
  while (std::getline(in, line)) {
    std::string_view text = Trim(line);
    if (const auto hash = text.find('#'); hash != std::string_view::npos) {
      text = Trim(text.substr(0, hash));
    }
    if (text.empty()) continue;
    if (text.front() == '[') {
      if (in_net) break;  // [net] is over
      in_net = text == "[net]" || text == "[network]";
      continue;
    }
    if (!in_net) continue;
    const auto eq = text.find('=');
    if (eq == std::string_view::npos) continue;
    const std::string_view key = Trim(text.substr(0, eq));
    const std::string_view value = Trim(text.substr(eq + 1));
    if (key == "width" && !ParsePositiveInt(value, size.width_px)) {
      return Precondition(field, "[net] width '" + std::string(value) + "' is not a positive int");
    }
    if (key == "height" && !ParsePositiveInt(value, size.height_px)) {
      return Precondition(field, "[net] height '" + std::string(value) + "' is not a positive int");
    }
  }
  if (size.width_px <= 0 || size.height_px <= 0) {
    return Precondition(field, "no [net] width and height in darknet config '" + path + "'");
  }
  return size;
}

Result<std::uint64_t> ReadDarknetPayloadBytes(const std::string& path, const std::string& field) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return Precondition(field, "cannot read darknet weights '" + path + "'");
  const auto size = static_cast<std::uint64_t>(in.tellg());
  std::array<std::int32_t, 3> version{};
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(version.data()), sizeof(version))) {
    return Precondition(field, "darknet weights '" + path + "' are shorter than their header");
  }
  const auto [major, minor, revision] = version;
  (void)revision;
  // The rule darknet (and OpenCV's importer) use for the width of `seen`.
  const bool wide_seen = major * 10 + minor >= 2 && major < 1000 && minor < 1000;
  const std::uint64_t header = sizeof(version) + (wide_seen ? 8u : 4u);
  if (size < header) {
    return Precondition(field, "darknet weights '" + path + "' are shorter than their header");
  }
  return size - header;
}

}  // namespace graspd::detection_internal

#include "core/capture/files/capture_files_json.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace graspd::capture_json {

Result<Json> ParseFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return Error{ErrorCode::kNotFound, path.filename().string(), "cannot open " + path.string()};
  std::stringstream buffer;
  buffer << in.rdbuf();
  Json json = Json::parse(buffer.str(), nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded()) return InvalidArgument(path.filename().string(), "is not valid JSON");
  if (!json.is_object()) return InvalidArgument(path.filename().string(), "is not a JSON object");
  return json;
}

std::string Field(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

Result<std::optional<double>> OptionalNumber(const Json& object, const std::string& key,
                                             const std::string& prefix) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) return std::optional<double>{};
  if (!it->is_number()) return InvalidArgument(Field(prefix, key), "must be a number");
  const double value = it->get<double>();
  if (!std::isfinite(value)) return InvalidArgument(Field(prefix, key), "must be finite");
  return std::optional<double>{value};
}

Result<double> RequiredNumber(const Json& object, const std::string& key,
                              const std::string& prefix) {
  Result<std::optional<double>> value = OptionalNumber(object, key, prefix);
  if (!value.ok()) return value.error();
  if (!value.value()) return InvalidArgument(Field(prefix, key), "is missing");
  return **value;
}

Result<std::optional<std::string>> OptionalString(const Json& object, const std::string& key,
                                                  const std::string& prefix) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) return std::optional<std::string>{};
  if (!it->is_string()) return InvalidArgument(Field(prefix, key), "must be a string");
  return std::optional<std::string>{it->get<std::string>()};
}

Result<std::string> RequiredString(const Json& object, const std::string& key,
                                   const std::string& prefix) {
  Result<std::optional<std::string>> value = OptionalString(object, key, prefix);
  if (!value.ok()) return value.error();
  if (!value.value() || value.value()->empty()) {
    return InvalidArgument(Field(prefix, key), "is missing");
  }
  return **value;
}

Result<std::array<double, 16>> RequiredMatrix4(const Json& object, const std::string& key,
                                               const std::string& prefix) {
  const std::string field = Field(prefix, key);
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) return InvalidArgument(field, "is missing");
  std::array<double, 16> m{};
  std::size_t count = 0;
  auto take = [&](const Json& value) -> bool {
    if (!value.is_number() || count >= 16) return false;
    m[count++] = value.get<double>();
    return true;
  };
  bool ok = it->is_array();
  if (ok && it->size() == 4) {
    for (const Json& row : *it) {
      ok = ok && row.is_array() && row.size() == 4;
      if (!ok) break;
      for (const Json& value : row) ok = ok && take(value);
    }
  } else if (ok && it->size() == 16) {
    for (const Json& value : *it) ok = ok && take(value);
  } else {
    ok = false;
  }
  if (!ok || count != 16) {
    return InvalidArgument(field, "must be a 4x4 matrix (4 rows of 4 numbers, or 16 numbers)");
  }
  return m;
}

std::optional<std::filesystem::path> ResolveImage(const std::filesystem::path& folder,
                                                  const std::string& relative) {
  std::error_code ec;
  const std::filesystem::path path = folder / relative;
  if (std::filesystem::is_regular_file(path, ec)) return path;
  if (path.has_extension()) return std::nullopt;
  for (const char* extension : {".png", ".jpg", ".jpeg", ".PNG", ".JPG", ".JPEG"}) {
    std::filesystem::path candidate = path;
    candidate += extension;
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

}  // namespace graspd::capture_json

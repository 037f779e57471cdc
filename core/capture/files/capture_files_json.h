#pragma once
// JSON helpers shared by the capture file readers (capture_files*.cc): typed
// look-ups whose errors name the key as a dotted path ("frames[3].fl_x").
// Internal to graspd_core_capture_files.

#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/common/result.h"

namespace graspd::capture_json {

using Json = nlohmann::json;

// Parses a whole file. NOT_FOUND when it cannot be opened, INVALID_ARGUMENT
// naming the file when it is not a JSON object.
Result<Json> ParseFile(const std::filesystem::path& path);

std::string Field(const std::string& prefix, const std::string& key);

// A finite number at `key`; std::nullopt when absent. INVALID_ARGUMENT when
// present but not a finite number.
Result<std::optional<double>> OptionalNumber(const Json& object, const std::string& key,
                                             const std::string& prefix);
Result<double> RequiredNumber(const Json& object, const std::string& key,
                              const std::string& prefix);
Result<std::optional<std::string>> OptionalString(const Json& object, const std::string& key,
                                                  const std::string& prefix);
Result<std::string> RequiredString(const Json& object, const std::string& key,
                                   const std::string& prefix);
// A 4x4 matrix as 4 rows of 4 numbers (or 16 numbers, row-major) at `key`.
Result<std::array<double, 16>> RequiredMatrix4(const Json& object, const std::string& key,
                                               const std::string& prefix);

// The image at folder/relative; when it is missing and has no extension, the
// first of .png .jpg .jpeg .PNG .JPG .JPEG that exists (nerfstudio's habit).
std::optional<std::filesystem::path> ResolveImage(const std::filesystem::path& folder,
                                                  const std::string& relative);

}  // namespace graspd::capture_json

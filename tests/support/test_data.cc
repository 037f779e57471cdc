#include "tests/support/test_data.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace graspd::testing {

std::string SourcePath(const std::string& relative) { return (SourceDir() / relative).string(); }

std::filesystem::path DataDir() {
  if (const char* env = std::getenv("GRASP_DATA_DIR"); env != nullptr && env[0] != '\0') {
    return env;
  }
  return SourceDir() / ".." / "shared" / "data";
}

std::filesystem::path DataPath(const std::string& relative) { return DataDir() / relative; }

bool InCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

std::string ReadFileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace graspd::testing

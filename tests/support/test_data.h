#pragma once
// Locating the shared real data (../shared/data, or $GRASP_DATA_DIR). A test
// that needs a file calls GRASPD_REQUIRE_DATA(path): under CI=true a missing
// file fails the test, elsewhere it skips with a message naming the file.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace graspd::testing {

// The repository root this binary was built from (for committed files: configs, model cards).
// A function, not a macro in every test's command line: an absolute path there made every test
// compile miss the compiler cache at a new clone path (bench/RESULTS.md "Whole .ci/run").
std::filesystem::path SourceDir();
// SourceDir() / relative, as a string.
std::string SourcePath(const std::string& relative);
// $GRASP_DATA_DIR, else SourceDir()/../shared/data.
std::filesystem::path DataDir();
// DataDir() / relative.
std::filesystem::path DataPath(const std::string& relative);
bool InCi();
// Reads a whole file; empty string when it cannot be read.
std::string ReadFileBytes(const std::filesystem::path& path);

}  // namespace graspd::testing

#define GRASPD_REQUIRE_DATA(path)                                                     \
  do {                                                                                \
    if (!std::filesystem::exists(path)) {                                             \
      if (::graspd::testing::InCi()) {                                                \
        FAIL() << "required data file missing (CI=true): " << (path).string();        \
      } else {                                                                        \
        GTEST_SKIP() << "data file missing, set GRASP_DATA_DIR: " << (path).string(); \
      }                                                                               \
    }                                                                                 \
  } while (false)

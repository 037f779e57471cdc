// Secret files (tokens, TLS keys) must not be open to other users: the mode
// is checked on a real file in a temporary folder.
#include "core/common/secret_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace graspd {
namespace {

std::string SecretAt(mode_t mode) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("graspd_secret_file_test_" + std::to_string(getpid()) + ".txt"))
                               .string();
  std::ofstream(path) << "secret";
  EXPECT_EQ(::chmod(path.c_str(), mode), 0);
  return path;
}

TEST(SecretFileTest, OwnerOnlyIsAccepted) {
  EXPECT_EQ(SecretFileProblem(SecretAt(0600)), std::nullopt);
  EXPECT_EQ(SecretFileProblem(SecretAt(0400)), std::nullopt);
}

TEST(SecretFileTest, WorldAccessIsRefusedNamingTheMode) {
  const std::string path = SecretAt(0644);
  const std::optional<std::string> problem = SecretFileProblem(path);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(*problem, "'" + path + "' is open to group or others (mode 0644); chmod 600 it");
  EXPECT_TRUE(SecretFileProblem(SecretAt(0604)).has_value());
  EXPECT_TRUE(SecretFileProblem(SecretAt(0660)).has_value());  // group may write
}

TEST(SecretFileTest, GroupReadIsRefusedUnlessRootOwnsTheFile) {
  const std::string path = SecretAt(0640);
  // A root-owned 0440/0640 file is how Kubernetes mounts a Secret with fsGroup.
  EXPECT_EQ(SecretFileProblem(path).has_value(), ::geteuid() != 0);
}

TEST(SecretFileTest, MissingFileIsLeftToTheReader) {
  EXPECT_EQ(SecretFileProblem("/nonexistent/graspd/secret"), std::nullopt);
}

}  // namespace
}  // namespace graspd

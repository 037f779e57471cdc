#include "server/security/token_file.h"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace graspd::server {
namespace {

std::string ErrorOf(const std::string& yaml) {
  Result<std::vector<ClientToken>> parsed = ParseTokenFile(yaml);
  return parsed.ok() ? "" : parsed.error().ToString();
}

TEST(TokenFileTest, ParsesNamesTokensAndRoles) {
  Result<std::vector<ClientToken>> parsed = ParseTokenFile(
      "tokens:\n"
      "  - name: cell-1-bridge\n"
      "    token: \"aaaaaaaaaaaaaaaa\"\n"
      "    roles: [bridge]\n"
      "  - {name: ops, token: bbbbbbbbbbbbbbbbbbbb, roles: [operator, planner]}\n");
  ASSERT_TRUE(parsed.ok()) << parsed.error().ToString();
  ASSERT_EQ(parsed->size(), 2u);
  EXPECT_EQ((*parsed)[0].name, "cell-1-bridge");
  EXPECT_EQ((*parsed)[0].token, "aaaaaaaaaaaaaaaa");
  EXPECT_EQ((*parsed)[0].roles, std::vector<Role>{Role::kBridge});
  EXPECT_EQ((*parsed)[1].roles, (std::vector<Role>{Role::kOperator, Role::kPlanner}));
}

TEST(TokenFileTest, ErrorsNameTheEntryAndNeverTheToken) {
  const std::string ok0 = "  - {name: a, token: aaaaaaaaaaaaaaaa, roles: [planner]}\n";
  const std::string ok1 = "  - {name: b, token: bbbbbbbbbbbbbbbb, roles: [planner]}\n";
  EXPECT_EQ(
      ErrorOf("tokens:\n" + ok0 + ok1 + "  - {name: c, token: cccccccccccccccc, roles: [x]}\n"),
      "auth.tokens_file: tokens[2].roles: unknown role 'x' (expected planner, operator or "
      "bridge)");
  EXPECT_EQ(
      ErrorOf("tokens:\n" + ok0 + "  - {name: a, token: cccccccccccccccc, roles: [bridge]}\n"),
      "auth.tokens_file: tokens[1].name: duplicate name 'a'");
  const std::string same_token =
      ErrorOf("tokens:\n" + ok0 + "  - {name: b, token: aaaaaaaaaaaaaaaa, roles: [bridge]}\n");
  EXPECT_EQ(same_token, "auth.tokens_file: tokens[1].token: same token as an earlier entry");
  const std::string short_token =
      ErrorOf("tokens:\n  - {name: a, token: secret-15-chars, roles: [planner]}\n");
  EXPECT_NE(short_token.find("tokens[0].token: shorter than 16 characters"), std::string::npos);
  EXPECT_EQ(short_token.find("secret-15-chars"), std::string::npos);
  EXPECT_EQ(ErrorOf("tokens:\n  - {name: a, roles: [planner]}\n"),
            "auth.tokens_file: tokens[0].token: missing");
  EXPECT_EQ(ErrorOf("tokens:\n  - {token: aaaaaaaaaaaaaaaa, roles: [planner]}\n"),
            "auth.tokens_file: tokens[0].name: missing");
  EXPECT_EQ(ErrorOf("tokens:\n  - {name: a, token: aaaaaaaaaaaaaaaa, roles: []}\n"),
            "auth.tokens_file: tokens[0].roles: expected a non-empty list of roles");
  EXPECT_EQ(ErrorOf("tokens:\n  - {name: a, token: aaaaaaaaaaaaaaaa, roles: [planner, planner]}\n"),
            "auth.tokens_file: tokens[0].roles: role 'planner' listed twice");
  EXPECT_EQ(ErrorOf("tokens:\n  - {name: a, token: aaaaaaaaaaaaaaaa, roles: [planner], x: 1}\n"),
            "auth.tokens_file: tokens[0].x: unknown key (expected name, token, roles, robots)");
  EXPECT_EQ(ErrorOf("tokens: []\n"), "auth.tokens_file: tokens: expected a non-empty list");
  EXPECT_EQ(ErrorOf("clients: 1\n"), "auth.tokens_file: expected a mapping with a 'tokens' list");
  EXPECT_EQ(ErrorOf("tokens: [\n"), "auth.tokens_file: not valid YAML (line 2)");
}

TEST(TokenFileTest, UnreadableFileNamesTheKey) {
  Result<std::vector<ClientToken>> loaded = LoadTokenFile("/nonexistent/tokens.yaml");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.error().ToString(), "auth.tokens_file: cannot read '/nonexistent/tokens.yaml'");
}

TEST(TokenFileTest, RobotsListLimitsAnEntryAndIsOptional) {
  Result<std::vector<ClientToken>> parsed = ParseTokenFile(
      "tokens:\n"
      "  - {name: cell-1-bridge, token: aaaaaaaaaaaaaaaa, roles: [bridge], robots: [cell-1]}\n"
      "  - {name: ops, token: bbbbbbbbbbbbbbbb, roles: [operator], robots: [cell-1, cell-2]}\n"
      "  - {name: all, token: cccccccccccccccc, roles: [operator]}\n");
  ASSERT_TRUE(parsed.ok()) << parsed.error().ToString();
  ASSERT_EQ(parsed->size(), 3u);
  EXPECT_EQ((*parsed)[0].robots, std::vector<std::string>{"cell-1"});
  EXPECT_EQ((*parsed)[1].robots, (std::vector<std::string>{"cell-1", "cell-2"}));
  EXPECT_EQ((*parsed)[2].robots, std::nullopt);  // no list: every robot

  const std::string head = "tokens:\n  - {name: a, token: aaaaaaaaaaaaaaaa, roles: [bridge], ";
  EXPECT_EQ(ErrorOf(head + "robots: []}\n"),
            "auth.tokens_file: tokens[0].robots: expected a non-empty list of robot names (omit "
            "the key for every robot)");
  EXPECT_EQ(ErrorOf(head + "robots: [x, x]}\n"),
            "auth.tokens_file: tokens[0].robots: robot 'x' listed twice");
  EXPECT_EQ(ErrorOf(head + "robots: cell-1}\n"),
            "auth.tokens_file: tokens[0].robots: expected a non-empty list of robot names (omit "
            "the key for every robot)");
}

TEST(TokenFileTest, FileOpenToOtherUsersIsRefusedNamingTheKeyAndMode) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "token_file_test_world_readable.yaml").string();
  std::ofstream(path) << "tokens:\n  - {name: a, token: aaaaaaaaaaaaaaaa, roles: [planner]}\n";
  ASSERT_EQ(::chmod(path.c_str(), 0644), 0);
  Result<std::vector<ClientToken>> loaded = LoadTokenFile(path);
  ASSERT_FALSE(loaded.ok()) << "a world-readable tokens file was accepted";
  EXPECT_EQ(
      loaded.error().ToString(),
      "auth.tokens_file: '" + path + "' is open to group or others (mode 0644); chmod 600 it");
  ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
  EXPECT_TRUE(LoadTokenFile(path).ok());
}

}  // namespace
}  // namespace graspd::server

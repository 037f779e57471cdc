// The cell file's graspd_tls / graspd_token_file keys and the link they make.
#include "robot_bridge/bridge/graspd_link.h"

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "tests/support/test_certificates.h"

namespace graspd::bridge {
namespace {

const std::string kCell = "robot_name: r\narms:\n  - name: a\n";

std::string ErrorOf(const std::string& yaml) {
  Result<CellConfig> cell = ParseCellConfig(yaml);
  return cell.ok() ? "ok" : cell.error().ToString();
}

TEST(GraspdLinkTest, CellFileKeys) {
  Result<CellConfig> cell = ParseCellConfig(
      kCell +
      "graspd_tls: {ca_file: /c.pem, cert_file: /b.pem, key_file: /b.key, server_name: g}\n" +
      "graspd_token_file: /t\n");
  ASSERT_TRUE(cell.ok()) << cell.error().ToString();
  EXPECT_EQ(cell->graspd_tls.ca_file, "/c.pem");
  EXPECT_EQ(cell->graspd_tls.cert_file, "/b.pem");
  EXPECT_EQ(cell->graspd_tls.key_file, "/b.key");
  EXPECT_EQ(cell->graspd_tls.server_name, "g");
  EXPECT_TRUE(cell->graspd_tls.enabled());
  EXPECT_EQ(cell->graspd_token_file, "/t");
  EXPECT_FALSE(ParseCellConfig(kCell)->graspd_tls.enabled());

  EXPECT_EQ(ErrorOf(kCell + "graspd_tls: {ca: /c.pem}\n"),
            "graspd_tls.ca: unknown key (ca_file, cert_file, key_file, server_name)");
  EXPECT_EQ(ErrorOf(kCell + "graspd_tls: {cert_file: /b.pem}\n"),
            "graspd_tls.key_file: is required with graspd_tls.cert_file");
  EXPECT_EQ(ErrorOf(kCell + "graspd_tls: {key_file: /b.key}\n"),
            "graspd_tls.cert_file: is required with graspd_tls.key_file");
  EXPECT_EQ(ErrorOf(kCell + "graspd_tls: {ca_file: \"\"}\n"), "graspd_tls.ca_file: is empty");
  EXPECT_EQ(ErrorOf(kCell + "graspd_tls: {ca_file: [1]}\n"),
            "graspd_tls.ca_file: has the wrong type");
  EXPECT_EQ(ErrorOf(kCell + "graspd_tls: /c.pem\n"), "graspd_tls: must be a map");
  EXPECT_EQ(ErrorOf(kCell + "graspd_token_file: [a]\n"), "graspd_token_file: has the wrong type");
}

TEST(GraspdLinkTest, FilesAreReadAndCheckedNamingTheirKey) {
  graspd::testing::TestCertificates certs;
  CellConfig cell;
  Result<GraspdLink> plain = LoadGraspdLink(cell);
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->credentials, nullptr);
  EXPECT_EQ(plain->token, "");

  cell.graspd_tls = {certs.ca_cert(), certs.client_cert(), certs.client_key(), "localhost"};
  cell.graspd_token_file = certs.WriteFile("t", "  bridge-token-0123456789\n");
  Result<GraspdLink> link = LoadGraspdLink(cell);
  ASSERT_TRUE(link.ok()) << link.error().ToString();
  EXPECT_NE(link->credentials, nullptr);
  EXPECT_EQ(link->token, "bridge-token-0123456789");
  EXPECT_EQ(link->server_name, "localhost");

  CellConfig bad = cell;
  bad.graspd_tls.ca_file = certs.dir() + "/missing.pem";
  EXPECT_EQ(LoadGraspdLink(bad).error().ToString(),
            "graspd_tls.ca_file: cannot read '" + bad.graspd_tls.ca_file + "'");
  bad = cell;
  bad.graspd_tls.key_file = certs.WriteFile("not.pem", "hello\n");
  EXPECT_EQ(LoadGraspdLink(bad).error().field, "graspd_tls.key_file");
  bad = cell;
  bad.graspd_token_file = certs.WriteFile("empty", "\n");
  EXPECT_EQ(LoadGraspdLink(bad).error().field, "graspd_token_file");
  bad.graspd_token_file = certs.dir() + "/none";
  EXPECT_EQ(LoadGraspdLink(bad).error().field, "graspd_token_file");
}

TEST(GraspdLinkTest, TokenIsNeverSentInPlaintextToTheNetwork) {
  graspd::testing::TestCertificates certs;
  CellConfig cell;
  cell.graspd_token_file = certs.WriteFile("t", "bridge-token-0123456789\n");
  cell.graspd_address = "graspd.example.internal:50051";
  Result<GraspdLink> plain = LoadGraspdLink(cell);
  ASSERT_FALSE(plain.ok()) << "the bridge would send its token in plaintext to the network";
  EXPECT_EQ(plain.error().ToString(),
            "graspd_token_file: the token would be sent in plaintext to "
            "'graspd.example.internal:50051': set graspd_tls (graspd with tls.cert_file) or "
            "reach graspd on a loopback or unix: address");
  // Loopback and unix sockets never leave the machine; TLS protects the rest.
  for (const char* local : {"127.0.0.1:50051", "localhost:50051", "unix:/run/graspd.sock"}) {
    cell.graspd_address = local;
    EXPECT_TRUE(LoadGraspdLink(cell).ok()) << local;
  }
  cell.graspd_address = "graspd.example.internal:50051";
  cell.graspd_tls.ca_file = certs.ca_cert();
  EXPECT_TRUE(LoadGraspdLink(cell).ok());
}

TEST(GraspdLinkTest, KeyAndTokenFilesOpenToOtherUsersAreRefused) {
  graspd::testing::TestCertificates certs;
  CellConfig cell;
  cell.graspd_tls = {certs.ca_cert(), certs.client_cert(), certs.client_key(), "localhost"};
  cell.graspd_token_file = certs.WriteFile("t", "bridge-token-0123456789\n");
  ASSERT_TRUE(LoadGraspdLink(cell).ok());
  ASSERT_EQ(::chmod(cell.graspd_token_file.c_str(), 0644), 0);
  Result<GraspdLink> open_token = LoadGraspdLink(cell);
  ASSERT_FALSE(open_token.ok()) << "a world-readable token file was accepted";
  EXPECT_EQ(open_token.error().ToString(), "graspd_token_file: '" + cell.graspd_token_file +
                                               "' is open to group or others (mode 0644); chmod "
                                               "600 it");
  ASSERT_EQ(::chmod(cell.graspd_token_file.c_str(), 0600), 0);
  ASSERT_EQ(::chmod(certs.client_key().c_str(), 0604), 0);
  Result<GraspdLink> open_key = LoadGraspdLink(cell);
  ASSERT_FALSE(open_key.ok()) << "a world-readable client key was accepted";
  EXPECT_EQ(open_key.error().field, "graspd_tls.key_file");
  EXPECT_NE(open_key.error().message.find("(mode 0604)"), std::string::npos);
}

}  // namespace
}  // namespace graspd::bridge

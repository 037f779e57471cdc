#pragma once
// Certificates made for one test with the openssl command-line tool in a fresh
// temporary folder (removed with the object): a CA, a server certificate it
// signs (SAN IP:127.0.0.1 and DNS:localhost), a client certificate it signs,
// and a rogue CA with a client certificate of its own. EC P-256 keys, valid for
// two days. Throws std::runtime_error when openssl fails. Not thread-safe.

#include <string>

namespace graspd::testing {

class TestCertificates {
 public:
  TestCertificates();
  ~TestCertificates();
  TestCertificates(const TestCertificates&) = delete;
  TestCertificates& operator=(const TestCertificates&) = delete;

  const std::string& dir() const { return dir_; }
  // Paths of PEM files in dir().
  std::string ca_cert() const { return dir_ + "/ca.pem"; }
  std::string server_cert() const { return dir_ + "/server.pem"; }
  std::string server_key() const { return dir_ + "/server.key"; }
  std::string client_cert() const { return dir_ + "/client.pem"; }
  std::string client_key() const { return dir_ + "/client.key"; }
  std::string rogue_ca_cert() const { return dir_ + "/rogue_ca.pem"; }
  std::string rogue_client_cert() const { return dir_ + "/rogue_client.pem"; }
  std::string rogue_client_key() const { return dir_ + "/rogue_client.key"; }

  // Writes `content` to dir()/name, mode 0600 (secret files must be), and returns the path.
  std::string WriteFile(const std::string& name, const std::string& content) const;

 private:
  std::string dir_;
};

// The whole file; throws std::runtime_error when it cannot be read.
std::string ReadTextFile(const std::string& path);

}  // namespace graspd::testing

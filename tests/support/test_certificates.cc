#include "tests/support/test_certificates.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace graspd::testing {
namespace {

void Run(const std::string& dir, const std::string& command) {
  // Quiet on success; openssl's own messages go to dir/openssl.log for a failure.
  const std::string line = "cd '" + dir + "' && " + command + " >>openssl.log 2>&1";
  if (std::system(line.c_str()) != 0) {
    throw std::runtime_error("openssl failed: " + command + "\n" +
                             ReadTextFile(dir + "/openssl.log"));
  }
}

constexpr char kNewEcKey[] = "-newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes";

void MakeCa(const std::string& dir, const std::string& name) {
  Run(dir, std::string("openssl req -x509 ") + kNewEcKey + " -keyout " + name + ".key -out " +
               name + ".pem -days 2 -subj /CN=" + name);
}

void MakeSigned(const std::string& dir, const std::string& name, const std::string& ca,
                const std::string& cn, const std::string& ext_file) {
  Run(dir, std::string("openssl req ") + kNewEcKey + " -keyout " + name + ".key -out " + name +
               ".csr -subj /CN=" + cn);
  Run(dir, "openssl x509 -req -in " + name + ".csr -CA " + ca + ".pem -CAkey " + ca +
               ".key -CAcreateserial -out " + name + ".pem -days 2 -extfile " + ext_file);
}

}  // namespace

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TestCertificates::TestCertificates() {
  std::string pattern = (std::filesystem::temp_directory_path() / "graspd-certs-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  dir_ = pattern;
  WriteFile("server.ext",
            "subjectAltName=IP:127.0.0.1,DNS:localhost\nextendedKeyUsage=serverAuth\n");
  WriteFile("client.ext", "extendedKeyUsage=clientAuth\n");
  MakeCa(dir_, "ca");
  MakeSigned(dir_, "server", "ca", "localhost", "server.ext");
  MakeSigned(dir_, "client", "ca", "graspd-test-client", "client.ext");
  MakeCa(dir_, "rogue_ca");
  MakeSigned(dir_, "rogue_client", "rogue_ca", "graspd-test-client", "client.ext");
}

TestCertificates::~TestCertificates() {
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

std::string TestCertificates::WriteFile(const std::string& name, const std::string& content) const {
  const std::string path = dir_ + "/" + name;
  {
    std::ofstream out(path, std::ios::binary);
    out << content;
    if (!out) throw std::runtime_error("cannot write " + path);
  }
  // graspd, graspctl and the bridge refuse secret files others can read.
  std::filesystem::permissions(
      path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  return path;
}

}  // namespace graspd::testing

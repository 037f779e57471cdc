#include "server/security/server_tls.h"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include <fstream>
#include <memory>
#include <sstream>

#include "core/common/secret_file.h"

namespace graspd::server {
namespace {

struct BioFree {
  void operator()(BIO* bio) const { BIO_free(bio); }
};
struct X509Free {
  void operator()(X509* cert) const { X509_free(cert); }
};
struct KeyFree {
  void operator()(EVP_PKEY* key) const { EVP_PKEY_free(key); }
};
using BioPtr = std::unique_ptr<BIO, BioFree>;
using CertPtr = std::unique_ptr<X509, X509Free>;
using KeyPtr = std::unique_ptr<EVP_PKEY, KeyFree>;

Result<std::string> ReadFile(const std::string& path, const std::string& key) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return InvalidArgument(key, "cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

BioPtr MemoryBio(const std::string& pem) {
  return BioPtr(BIO_new_mem_buf(pem.data(), static_cast<int>(pem.size())));
}

CertPtr FirstCertificate(const std::string& pem) {
  BioPtr bio = MemoryBio(pem);
  return CertPtr(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
}

Result<ServerTlsMaterial> LoadChecked(const TlsServerConfig& config) {
  if (config.cert_file.empty()) return InvalidArgument("tls.cert_file", "required for TLS");
  if (config.key_file.empty()) {
    return InvalidArgument("tls.key_file", "required when tls.cert_file is set");
  }
  ServerTlsMaterial material;
  Result<std::string> cert = ReadFile(config.cert_file, "tls.cert_file");
  if (!cert.ok()) return cert.error();
  material.cert_chain = std::move(cert).value();
  const CertPtr leaf = FirstCertificate(material.cert_chain);
  if (leaf == nullptr) {
    return InvalidArgument("tls.cert_file", "'" + config.cert_file + "' holds no PEM certificate");
  }
  Result<std::string> key = ReadFile(config.key_file, "tls.key_file");
  if (!key.ok()) return key.error();
  if (std::optional<std::string> problem = SecretFileProblem(config.key_file)) {
    return InvalidArgument("tls.key_file", *problem);
  }
  material.private_key = std::move(key).value();
  BioPtr key_bio = MemoryBio(material.private_key);
  const KeyPtr private_key(PEM_read_bio_PrivateKey(key_bio.get(), nullptr, nullptr, nullptr));
  if (private_key == nullptr) {
    return InvalidArgument(
        "tls.key_file", "'" + config.key_file + "' holds no PEM private key (or it is encrypted)");
  }
  if (X509_check_private_key(leaf.get(), private_key.get()) != 1) {
    return InvalidArgument(
        "tls.key_file", "'" + config.key_file + "' is not the key of tls.cert_file's certificate");
  }
  if (!config.client_ca_file.empty()) {
    Result<std::string> ca = ReadFile(config.client_ca_file, "tls.client_ca_file");
    if (!ca.ok()) return ca.error();
    material.client_ca = std::move(ca).value();
    if (FirstCertificate(material.client_ca) == nullptr) {
      return InvalidArgument("tls.client_ca_file",
                             "'" + config.client_ca_file + "' holds no PEM certificate");
    }
  }
  return material;
}

}  // namespace

Result<ServerTlsMaterial> LoadServerTls(const TlsServerConfig& config) {
  Result<ServerTlsMaterial> result = LoadChecked(config);
  // A failed parse leaves entries on this thread's OpenSSL error queue; gRPC's
  // own TLS code must not find them later.
  ERR_clear_error();
  return result;
}

}  // namespace graspd::server

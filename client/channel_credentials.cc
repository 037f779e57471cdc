#include "client/channel_credentials.h"

#include <fstream>
#include <sstream>

#include "core/common/local_address.h"
#include "core/common/secret_file.h"

namespace graspd::client {
namespace {

// The file's bytes into *out; "" or the error naming `member`.
std::string ReadPem(const std::string& path, const char* member, std::string* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::string(member) + ": cannot read '" + path + "'";
  std::ostringstream text;
  text << in.rdbuf();
  *out = text.str();
  if (out->find("-----BEGIN ") == std::string::npos) {
    return std::string(member) + ": '" + path + "' is not a PEM file";
  }
  return "";
}

}  // namespace

ChannelCredentialsResult MakeChannelCredentials(const ClientTlsOptions& tls) {
  ChannelCredentialsResult result;
  if (!tls.enabled) {
    result.credentials = grpc::InsecureChannelCredentials();
    return result;
  }
  if (tls.cert_file.empty() != tls.key_file.empty()) {
    result.error = tls.cert_file.empty() ? "cert_file: required with key_file"
                                         : "key_file: required with cert_file";
    return result;
  }
  grpc::SslCredentialsOptions options;  // empty roots = gRPC's default (system) roots
  if (!tls.ca_file.empty()) {
    result.error = ReadPem(tls.ca_file, "ca_file", &options.pem_root_certs);
    if (!result.error.empty()) return result;
  }
  if (!tls.cert_file.empty()) {
    result.error = ReadPem(tls.cert_file, "cert_file", &options.pem_cert_chain);
    if (result.error.empty()) {
      result.error = ReadPem(tls.key_file, "key_file", &options.pem_private_key);
    }
    if (result.error.empty()) {
      if (std::optional<std::string> problem = SecretFileProblem(tls.key_file)) {
        result.error = "key_file: " + *problem;
      }
    }
    if (!result.error.empty()) return result;
  }
  result.credentials = grpc::SslCredentials(options);
  return result;
}

std::string TokenTransportProblem(const std::string& address, const ClientTlsOptions& tls,
                                  const std::string& token) {
  if (token.empty() || tls.enabled || IsLocalAddress(address)) return "";
  return "would be sent in plaintext to '" + address +
         "': use TLS (graspd with tls.cert_file) or a loopback or unix: address";
}

void AddBearerToken(grpc::ClientContext& context, const std::string& token) {
  if (!token.empty()) context.AddMetadata("authorization", "Bearer " + token);
}

}  // namespace graspd::client

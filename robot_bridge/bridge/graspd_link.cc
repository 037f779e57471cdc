#include "robot_bridge/bridge/graspd_link.h"

#include <fstream>
#include <sstream>

#include "core/common/local_address.h"
#include "core/common/secret_file.h"

namespace graspd::bridge {
namespace {

Result<std::string> ReadWhole(const std::string& path, const std::string& key) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return InvalidArgument(key, "cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Result<std::string> ReadPem(const std::string& path, const std::string& key) {
  Result<std::string> text = ReadWhole(path, key);
  if (text.ok() && text->find("-----BEGIN ") == std::string::npos) {
    return InvalidArgument(key, "'" + path + "' is not a PEM file");
  }
  return text;
}

}  // namespace

Result<GraspdLink> LoadGraspdLink(const CellConfig& cell) {
  GraspdLink link;
  const GraspdTlsConfig& tls = cell.graspd_tls;
  if (tls.enabled()) {
    grpc::SslCredentialsOptions options;  // empty roots = the system's
    if (!tls.ca_file.empty()) {
      Result<std::string> ca = ReadPem(tls.ca_file, "graspd_tls.ca_file");
      if (!ca.ok()) return ca.error();
      options.pem_root_certs = std::move(ca).value();
    }
    if (!tls.cert_file.empty()) {
      Result<std::string> cert = ReadPem(tls.cert_file, "graspd_tls.cert_file");
      if (!cert.ok()) return cert.error();
      Result<std::string> key = ReadPem(tls.key_file, "graspd_tls.key_file");
      if (!key.ok()) return key.error();
      if (std::optional<std::string> problem = SecretFileProblem(tls.key_file)) {
        return InvalidArgument("graspd_tls.key_file", *problem);
      }
      options.pem_cert_chain = std::move(cert).value();
      options.pem_private_key = std::move(key).value();
    }
    link.credentials = grpc::SslCredentials(options);
    link.server_name = tls.server_name;
  }
  if (!cell.graspd_token_file.empty()) {
    Result<std::string> text = ReadWhole(cell.graspd_token_file, "graspd_token_file");
    if (!text.ok()) return text.error();
    if (std::optional<std::string> problem = SecretFileProblem(cell.graspd_token_file)) {
      return InvalidArgument("graspd_token_file", *problem);
    }
    if (!tls.enabled() && !IsLocalAddress(cell.graspd_address)) {
      return InvalidArgument("graspd_token_file",
                             "the token would be sent in plaintext to '" + cell.graspd_address +
                                 "': set graspd_tls (graspd with tls.cert_file) or reach graspd "
                                 "on a loopback or unix: address");
    }
    const auto begin = text->find_first_not_of(" \t\r\n");
    const auto end = text->find_last_not_of(" \t\r\n");
    if (begin == std::string::npos) {
      return InvalidArgument("graspd_token_file", "'" + cell.graspd_token_file + "' is empty");
    }
    link.token = text->substr(begin, end - begin + 1);
  }
  return link;
}

grpc::ChannelArguments LinkChannelArguments(const GraspdLink& link) {
  grpc::ChannelArguments args;
  // graspd binds a connection to the first token on it: never share this
  // channel's connection with another channel (another token) in the process.
  if (!link.token.empty()) args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
  if (link.credentials != nullptr && !link.server_name.empty()) {
    args.SetSslTargetNameOverride(link.server_name);
  }
  return args;
}

}  // namespace graspd::bridge

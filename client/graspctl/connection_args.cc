#include "client/graspctl/connection_args.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

#include <CLI/CLI.hpp>

#include "client/channel_credentials.h"
#include "client/graspctl/command.h"
#include "core/common/secret_file.h"

namespace graspd::graspctl {
namespace {

std::string Trimmed(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const auto end = text.find_last_not_of(" \t\r\n");
  return text.substr(begin, end - begin + 1);
}

}  // namespace

void AddConnectionFlags(CLI::App& app, ConnectionArgs& args) {
  app.add_flag("--tls", args.tls.enabled, "TLS to graspd (system roots unless --tls-ca)");
  app.add_option("--tls-ca", args.tls.ca_file,
                 "PEM roots for graspd's certificate (implies --tls)");
  app.add_option("--tls-cert", args.tls.cert_file,
                 "PEM client certificate for mutual TLS (implies --tls; needs --tls-key)");
  app.add_option("--tls-key", args.tls.key_file, "PEM key of --tls-cert (implies --tls)");
  app.add_option("--tls-server-name", args.tls.server_name,
                 "name to check graspd's certificate against (implies --tls)");
  app.add_option("--token-file", args.token_file,
                 "file holding the bearer token (else env GRASPD_TOKEN)");
}

std::string FinishConnectionArgs(ConnectionArgs& args, const std::string& server) {
  client::ClientTlsOptions& tls = args.tls;
  if (!tls.ca_file.empty() || !tls.cert_file.empty() || !tls.key_file.empty() ||
      !tls.server_name.empty()) {
    tls.enabled = true;
  }
  if (tls.enabled) {
    const client::ChannelCredentialsResult creds = client::MakeChannelCredentials(tls);
    if (!creds.error.empty()) {
      // "ca_file: ..." -> "--tls-ca: ..."
      static const std::pair<const char*, const char*> kFlags[] = {
          {"ca_file", "--tls-ca"}, {"cert_file", "--tls-cert"}, {"key_file", "--tls-key"}};
      std::string message = creds.error;
      for (const auto& [member, flag] : kFlags) {
        if (message.rfind(member, 0) == 0) message = flag + message.substr(std::strlen(member));
      }
      return UsageError(message);
    }
  }
  if (!args.token_file.empty()) {
    std::ifstream in(args.token_file, std::ios::binary);
    if (!in) return UsageError("--token-file: cannot read '" + args.token_file + "'");
    if (std::optional<std::string> problem = SecretFileProblem(args.token_file)) {
      return UsageError("--token-file: " + *problem);
    }
    std::ostringstream text;
    text << in.rdbuf();
    args.token = Trimmed(text.str());
    if (args.token.empty()) return UsageError("--token-file: '" + args.token_file + "' is empty");
  } else if (const char* env = std::getenv("GRASPD_TOKEN"); env != nullptr) {
    args.token = Trimmed(env);
  }
  const std::string problem = client::TokenTransportProblem(server, tls, args.token);
  if (!problem.empty()) {
    return UsageError(std::string(args.token_file.empty() ? "GRASPD_TOKEN" : "--token-file") +
                      ": the token " + problem + " (--tls / --tls-ca)");
  }
  return "";
}

void ApplyConnection(const ConnectionArgs& args, client::ClientOptions& options) {
  options.tls = args.tls;
  options.token = args.token;
}

}  // namespace graspd::graspctl

#include "server/security/server_credentials.h"

#include <grpc/grpc_security.h>

#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "core/common/check.h"
#include "server/security/client_identity.h"
#include "server/security/method_access.h"
#include "server/security/server_tls.h"
#include "server/security/token_authorizer.h"

namespace graspd::server {
namespace {

std::string_view SliceView(const grpc_slice& slice) {
  return {reinterpret_cast<const char*>(GRPC_SLICE_START_PTR(slice)), GRPC_SLICE_LENGTH(slice)};
}

grpc_status_code StatusFor(AuthVerdict verdict) {
  switch (verdict) {
    case AuthVerdict::kAllowed:
      return GRPC_STATUS_OK;
    case AuthVerdict::kUnauthenticated:
      return GRPC_STATUS_UNAUTHENTICATED;
    case AuthVerdict::kPermissionDenied:
      return GRPC_STATUS_PERMISSION_DENIED;
  }
  return GRPC_STATUS_UNAUTHENTICATED;
}

// The processor's state: the token table, and the lock that makes "bind this
// connection to its first client" atomic when calls on it are checked at once.
struct ProcessorState {
  explicit ProcessorState(std::vector<ClientToken> clients) : authorizer(std::move(clients)) {}
  const TokenAuthorizer authorizer;
  std::mutex bind_mu;
};

// The client name already bound to the connection whose auth context this is.
std::optional<std::string> BoundClient(const grpc_auth_context* context) {
  grpc_auth_property_iterator it =
      grpc_auth_context_find_properties_by_name(context, kClientNameProperty);
  const grpc_auth_property* property = grpc_auth_property_iterator_next(&it);
  if (property == nullptr) return std::nullopt;
  return std::string(property->value, property->value_length);
}

// grpc_auth_metadata_processor.process: runs on the transport for each call's
// initial metadata (":path" included); a non-OK status ends the call before
// the server creates a handler for it. Non-blocking, so it answers inline.
//
// gRPC 1.51 hands every call of a connection the connection's one auth context,
// so what is added here is seen by all later calls on it. The first call with a
// valid token therefore binds the connection to that client (its name and
// robots); a later call with another client's token on the same connection is
// refused, or it would act under the first client's identity.
void ProcessMetadata(void* state_ptr, grpc_auth_context* context, const grpc_metadata* md,
                     std::size_t num_md, grpc_process_auth_metadata_done_cb done, void* user_data) {
  auto& state = *static_cast<ProcessorState*>(state_ptr);
  std::string_view path;
  std::optional<std::string_view> authorization;
  const grpc_metadata* authorization_md = nullptr;
  for (std::size_t i = 0; i < num_md; ++i) {
    const std::string_view key = SliceView(md[i].key);
    if (key == ":path") {
      path = SliceView(md[i].value);
    } else if (key == "authorization" && authorization_md == nullptr) {
      authorization = SliceView(md[i].value);
      authorization_md = &md[i];
    }
  }
  const AuthDecision decision = state.authorizer.Check(path, authorization);
  if (decision.verdict != AuthVerdict::kAllowed) {
    done(user_data, nullptr, 0, nullptr, 0, StatusFor(decision.verdict), decision.message.c_str());
    return;
  }
  if (!decision.client_name.empty()) {
    std::lock_guard lock(state.bind_mu);
    const std::optional<std::string> bound = BoundClient(context);
    if (!bound.has_value()) {
      grpc_auth_context_add_property(context, kClientNameProperty, decision.client_name.data(),
                                     decision.client_name.size());
      if (decision.robots.has_value()) {
        // robot_access.h reads these: the marker says "limited", then one value per robot.
        grpc_auth_context_add_cstring_property(context, kClientRobotsLimitedProperty, "true");
        for (const std::string& robot : *decision.robots) {
          grpc_auth_context_add_property(context, kClientRobotProperty, robot.data(), robot.size());
        }
      }
    } else if (*bound != decision.client_name && AccessFor(path) != MethodAccess::kPublic) {
      done(user_data, nullptr, 0, nullptr, 0, GRPC_STATUS_UNAUTHENTICATED,
           "this connection already carries another client's token: use one connection per "
           "token");
      return;
    }
  }
  // Consumed: handlers (and their logs) never see the token.
  done(user_data, authorization_md, authorization_md == nullptr ? 0 : 1, nullptr, 0, GRPC_STATUS_OK,
       nullptr);
}

void DestroyState(void* state) { delete static_cast<ProcessorState*>(state); }

// Plaintext or TLS core credentials with the token processor attached.
class TokenCheckedServerCredentials final : public grpc::ServerCredentials {
 public:
  TokenCheckedServerCredentials(std::optional<ServerTlsMaterial> tls,
                                std::vector<ClientToken> clients)
      : tls_(std::move(tls)), clients_(std::move(clients)) {}

  void SetAuthMetadataProcessor(const std::shared_ptr<grpc::AuthMetadataProcessor>&) override {
    GRASPD_CHECK_MSG(false, "graspd's credentials carry their own token check");
  }

 private:
  int AddPortToServer(const std::string& addr, grpc_server* server) override {
    grpc_server_credentials* creds = nullptr;
    if (tls_.has_value()) {
      grpc_ssl_pem_key_cert_pair pair{tls_->private_key.c_str(), tls_->cert_chain.c_str()};
      creds = grpc_ssl_server_credentials_create_ex(
          tls_->client_ca.empty() ? nullptr : tls_->client_ca.c_str(), &pair, 1,
          tls_->client_ca.empty() ? GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE
                                  : GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY,
          nullptr);
    } else {
      creds = grpc_insecure_server_credentials_create();
    }
    // The processor owns its copy of the table; gRPC destroys it with the credentials.
    grpc_auth_metadata_processor processor{&ProcessMetadata, &DestroyState,
                                           new ProcessorState(clients_)};
    grpc_server_credentials_set_auth_metadata_processor(creds, processor);
    const int port = grpc_server_add_http2_port(server, addr.c_str(), creds);
    grpc_server_credentials_release(creds);
    return port;
  }

  std::optional<ServerTlsMaterial> tls_;
  std::vector<ClientToken> clients_;
};

std::shared_ptr<grpc::ServerCredentials> SslCredentials(const ServerTlsMaterial& tls) {
  grpc::SslServerCredentialsOptions options(
      tls.client_ca.empty() ? GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE
                            : GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY);
  options.pem_root_certs = tls.client_ca;
  options.pem_key_cert_pairs.push_back({tls.private_key, tls.cert_chain});
  return grpc::SslServerCredentials(options);
}

}  // namespace

Result<std::shared_ptr<grpc::ServerCredentials>> MakeServerCredentials(const TlsServerConfig& tls,
                                                                       const AuthConfig& auth) {
  std::optional<ServerTlsMaterial> material;
  if (!tls.cert_file.empty() || !tls.key_file.empty() || !tls.client_ca_file.empty()) {
    Result<ServerTlsMaterial> loaded = LoadServerTls(tls);
    if (!loaded.ok()) return loaded.error();
    material = std::move(loaded).value();
  }
  if (auth.tokens_file.empty()) {
    if (!material.has_value()) return grpc::InsecureServerCredentials();
    return SslCredentials(*material);
  }
  Result<std::vector<ClientToken>> clients = LoadTokenFile(auth.tokens_file);
  if (!clients.ok()) return clients.error();
  return std::shared_ptr<grpc::ServerCredentials>(std::make_shared<TokenCheckedServerCredentials>(
      std::move(material), std::move(clients).value()));
}

}  // namespace graspd::server

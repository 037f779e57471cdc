# server/security: TLS server credentials, the token file and the token check
# (a core auth metadata processor), and the client identity used for per-client limits.
find_package(gRPC CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenSSL REQUIRED)

graspd_library(graspd_server_security
  SOURCES client_identity.cc token_file.cc method_access.cc token_authorizer.cc server_tls.cc
          server_credentials.cc listen_exposure.cc robot_access.cc robot_audit.cc
  PUBLIC_DEPS gRPC::grpc++ graspd_core_common graspd_server_config graspd_server_logging
              graspd_proto
  PRIVATE_DEPS yaml-cpp OpenSSL::Crypto)

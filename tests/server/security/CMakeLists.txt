# TLS, mutual TLS and per-client tokens (server/security).
# graspd_test_certificates (tests/support/test_certificates.h) is defined here
# and also used by the client and bridge security tests, which come later.
add_library(graspd_test_certificates STATIC ${GRASPD_ROOT}/tests/support/test_certificates.cc)
target_include_directories(graspd_test_certificates PUBLIC ${GRASPD_ROOT})
graspd_target_warnings(graspd_test_certificates)

graspd_test(client_identity_test SOURCES client_identity_test.cc DEPS graspd_server_security)
graspd_test(token_file_test SOURCES token_file_test.cc DEPS graspd_server_security)
graspd_test(token_authorizer_test SOURCES token_authorizer_test.cc DEPS graspd_server_security)
graspd_test(tls_server_test SOURCES tls_server_test.cc
            DEPS graspd_server_test_support graspd_test_certificates)
graspd_test(token_auth_service_test SOURCES token_auth_service_test.cc
            DEPS graspd_server_test_support graspd_test_certificates)
# The graspd executable on a network address: robot control and tokens need TLS (findings 1, 2).
graspd_test(listen_exposure_binary_test SOURCES listen_exposure_binary_test.cc
            DEPS graspd_server_test_support graspd_test_certificates)
target_compile_definitions(listen_exposure_binary_test PRIVATE GRASPD_BINARY="$<TARGET_FILE:graspd>")
add_dependencies(listen_exposure_binary_test graspd)
# Robot identity: the tokens file's robots lists and the robot_audit log lines (finding 7).
graspd_test(robot_access_service_test SOURCES robot_access_service_test.cc
            DEPS graspd_server_test_support graspd_test_certificates)

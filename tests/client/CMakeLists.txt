find_package(nlohmann_json REQUIRED)

graspd_test(client_graspctl_test
  SOURCES graspctl_args_test.cc response_json_test.cc render_test.cc plan_request_test.cc
  DEPS graspd_graspctl opencv_imgcodecs nlohmann_json::nlohmann_json)

graspd_test(client_eval_cornell_test SOURCES eval_cornell_test.cc
            DEPS graspd_graspctl nlohmann_json::nlohmann_json)

# Against a real in-process server: only once the server library exists.
if(TARGET graspd_server_lib)
  graspd_test(client_server_test
    SOURCES client_server_test.cc
    DEPS graspd_graspctl graspd_server_lib nlohmann_json::nlohmann_json)
endif()

# The demo's end-to-end check: real graspd and graspctl processes on loopback.
if(TARGET graspd AND TARGET graspctl)
  add_test(NAME e2e_demo_test
           COMMAND bash ${GRASPD_ROOT}/scripts/e2e_demo_test.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(e2e_demo_test PROPERTIES
    TIMEOUT 300
    SKIP_RETURN_CODE 77
    ENVIRONMENT "GRASPD_BIN=$<TARGET_FILE:graspd>;GRASPCTL_BIN=$<TARGET_FILE:graspctl>")
endif()

# graspctl demo against a real in-process server on a synthetic folder.
if(TARGET graspd_server_lib)
  graspd_test(graspctl_demo_test SOURCES graspctl_demo_test.cc
              DEPS graspd_graspctl graspd_server_test_support graspd_demonstration_test_support
                   nlohmann_json::nlohmann_json opencv_imgcodecs opencv_videoio)
endif()

# graspctl capture against a real in-process server (pipeline D).
if(TARGET graspd_server_lib)
  graspd_test(capture_command_test SOURCES capture_command_test.cc
              DEPS graspd_graspctl graspd_server_test_support graspd_test_phone_capture
                   nlohmann_json::nlohmann_json)
endif()

# graspd-health-probe, the real binary, against a real in-process server.
if(TARGET graspd_server_lib AND TARGET graspd-health-probe)
  graspd_test(health_probe_test SOURCES health_probe_test.cc DEPS graspd_server_test_support)
  target_compile_definitions(health_probe_test
    PRIVATE GRASPD_HEALTH_PROBE_BINARY="$<TARGET_FILE:graspd-health-probe>")
  add_dependencies(health_probe_test graspd-health-probe)
endif()

# graspctl batch: manifest, shards and result files (no server).
graspd_test(client_batch_test
  SOURCES batch_manifest_test.cc batch_shard_test.cc batch_results_test.cc
  DEPS graspd_graspctl)

# graspctl's --tls* and --token-file flags against a TLS / mutual-TLS graspd with tokens.
if(TARGET graspd_server_lib)
  graspd_test(graspctl_security_test SOURCES graspctl_security_test.cc
              DEPS graspd_graspctl graspd_server_test_support graspd_test_certificates)
endif()

# graspctl batch against a loopback graspd, and round robin over several addresses.
if(TARGET graspd_server_lib)
  graspd_test(batch_command_test SOURCES batch_command_test.cc
              DEPS graspd_graspctl graspd_server_test_support nlohmann_json::nlohmann_json)
  graspd_test(client_channel_round_robin_test SOURCES client_channel_round_robin_test.cc
              DEPS graspd_client graspd_server_test_support)
endif()

# The C++ client never sends a token in plaintext to a network address.
graspd_test(client_token_transport_test SOURCES client_token_transport_test.cc DEPS graspd_client)

# Tests for gateway/ (see tests/CMakeLists.txt for han_add_gtest).

# hanctl's crypto subcommands, run as child processes of the test.
han_add_gtest(hanctl_crypto_tests SOURCES test_cli_crypto.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(hanctl_crypto_tests PRIVATE HANCTL="$<TARGET_FILE:hanctl>")
add_dependencies(hanctl_crypto_tests hanctl)

# hanctl zoo (the labelled motion zoo), run as a child process.
han_add_gtest(hanctl_zoo_tests SOURCES test_cli_zoo.cpp LIBS han::validator_zoo LABELS fast)
target_compile_definitions(hanctl_zoo_tests PRIVATE HANCTL="$<TARGET_FILE:hanctl>")
add_dependencies(hanctl_zoo_tests hanctl)

# --- HTTP server (g-http) ---
# The transport in-process on a real socket with a real registry (episode work: a controllable backend).
han_add_gtest(http_server_tests SOURCES test_http_server.cpp LIBS han::gateway_http Boost::headers LABELS fast)
# core.h (internal): the dispatcher without a socket, as the fuzz target drives it.
target_include_directories(http_server_tests PRIVATE ${CMAKE_SOURCE_DIR}/gateway/src/http)
han_compiles_asio(http_server_tests)
# The accept loop out of descriptors (a forked child server under a low RLIMIT_NOFILE): its own program, so
# that it forks before any thread exists.
han_add_gtest(http_accept_tests SOURCES test_http_accept.cpp LIBS han::gateway_http Boost::headers LABELS fast)
han_compiles_asio(http_accept_tests)
# The route table the server's Core registers, as JSON (tests/node/openapi_routes.mjs holds docs/openapi.yaml to it).
add_executable(http_route_table print_routes.cpp)
target_link_libraries(http_route_table PRIVATE han::gateway_http)
target_include_directories(http_route_table PRIVATE ${CMAKE_SOURCE_DIR}/gateway/src/http)
han_compiles_asio(http_route_table)
# --- end HTTP server ---

# hanctl on hostile JSON (issue 9): --batch isolation, no echo of unparsable input, duplicate keys.
han_add_gtest(hanctl_operator_tests SOURCES test_cli_operator.cpp LABELS fast)
target_compile_definitions(hanctl_operator_tests PRIVATE HANCTL="$<TARGET_FILE:hanctl>")
add_dependencies(hanctl_operator_tests hanctl)
han_add_gtest(hanctl_hostile_json_tests SOURCES test_cli_hostile_json.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(hanctl_hostile_json_tests PRIVATE HANCTL="$<TARGET_FILE:hanctl>")
add_dependencies(hanctl_hostile_json_tests hanctl)

# The episode pipeline (gateway library): config, novelty and provenance without many gate runs (fast);
# the accept paths on the real gate (slow: each gate run costs seconds).
# The quorum case serves its co-signer over the real HTTP server and makes the leader's CosignClient (internal).
han_add_gtest(gateway_pipeline_tests SOURCES test_pipeline_config.cpp test_pipeline_novelty.cpp
              test_pipeline_provenance.cpp test_pipeline_cosign.cpp LIBS han::gateway han::gateway_http
              SQLite::SQLite3 LABELS fast)
target_include_directories(gateway_pipeline_tests PRIVATE ${CMAKE_SOURCE_DIR}/gateway/src)
han_add_gtest(gateway_pipeline_accept_tests SOURCES test_pipeline_accept.cpp LIBS han::gateway SQLite::SQLite3
              LABELS slow)

# A co-signer catching up in pages (POST /v1/cosign/entries): a real leader pipeline and its CosignClient
# against a co-signer server on loopback.
han_add_gtest(cosign_paging_tests SOURCES test_cosign_paging.cpp LIBS han::gateway_http han::gateway han::chain
              SQLite::SQLite3 Boost::headers LABELS fast)
target_include_directories(cosign_paging_tests PRIVATE ${CMAKE_SOURCE_DIR}/gateway/src)
han_compiles_asio(cosign_paging_tests)

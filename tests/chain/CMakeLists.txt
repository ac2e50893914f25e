# On-chain tests: the contracts in contracts_abi/ (solc-js and hardhat@2 from npm, pinned in package-lock.json).
# Like tests/node, they fail loudly, never skip, when node or node_modules is missing.

# The committed ABIs and bytecode are exactly what the Solidity sources compile to.
if(HAN_NODE)
  add_test(NAME contracts_abi_current
           COMMAND ${HAN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/build_contracts.mjs --check)
else()
  add_test(NAME contracts_abi_current
           COMMAND sh -c "echo 'contracts_abi_current: FAILED: node is not installed (run scripts/setup.sh)' >&2; exit 1")
endif()
set_tests_properties(contracts_abi_current PROPERTIES LABELS "node;slow" TIMEOUT 300)

# The contracts on a real local EVM (hardhat node on a free loopback port), driven by han::chain. One CTest
# test for the whole suite, so that one node serves every case.
function(han_add_chain_test name)
  add_executable(${name} ${ARGN} hardhat_node.cpp)
  target_link_libraries(${name} PRIVATE han::chain han::registry SQLite::SQLite3 GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/registry ${CMAKE_SOURCE_DIR}/tests/common)
  target_compile_definitions(${name} PRIVATE HAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "node;slow" TIMEOUT 600)
endfunction()
han_add_chain_test(chain_e2e_tests test_chain_e2e.cpp test_publisher_crash.cpp test_audit.cpp)
target_compile_definitions(chain_e2e_tests PRIVATE HAN_HANCTL="$<TARGET_FILE:hanctl>")
add_dependencies(chain_e2e_tests hanctl)

# Issue 8 must-show: three `hanctl serve` processes (a leader, two co-signers; m = 2) on one hardhat node.
han_add_chain_test(quorum_e2e_tests test_quorum_e2e.cpp)
target_link_libraries(quorum_e2e_tests PRIVATE han::validator Boost::headers)
han_compiles_asio(quorum_e2e_tests)
target_compile_definitions(quorum_e2e_tests PRIVATE HAN_HANCTL="$<TARGET_FILE:hanctl>")
add_dependencies(quorum_e2e_tests hanctl)

# Anchoring from `hanctl serve` ([chain]): a gateway anchors by itself, once across a kill -9, and after
# the node was down; a loose key file or a co-signer with [chain] refuses to start.
han_add_chain_test(anchor_e2e_tests test_anchor_serve.cpp)
target_link_libraries(anchor_e2e_tests PRIVATE han::validator Boost::headers)
han_compiles_asio(anchor_e2e_tests)
target_compile_definitions(anchor_e2e_tests PRIVATE HAN_HANCTL="$<TARGET_FILE:hanctl>")
add_dependencies(anchor_e2e_tests hanctl)

# The quorum pieces without chain or server (fast): the quorum check, [quorum] config, a co-signer's log copy.
add_executable(quorum_unit_tests test_quorum_unit.cpp)
target_link_libraries(quorum_unit_tests PRIVATE han::gateway han::registry GTest::gtest GTest::gtest_main)
target_include_directories(quorum_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/registry ${CMAKE_SOURCE_DIR}/gateway/src)
add_test(NAME quorum_unit_tests COMMAND quorum_unit_tests)
set_tests_properties(quorum_unit_tests PROPERTIES LABELS "fast")

# chain::http_request's deadline over the name lookup too (fast; a replaced resolver, internal).
han_add_gtest(http_client_tests SOURCES test_http_client.cpp LIBS han::chain Boost::headers LABELS fast)
target_include_directories(http_client_tests PRIVATE ${CMAKE_SOURCE_DIR}/gateway/chain/src)
han_compiles_asio(http_client_tests)

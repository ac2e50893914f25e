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
set_tests_properties(contracts_abi_current PROPERTIES LABELS "node;fast" TIMEOUT 120)

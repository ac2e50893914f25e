# han::chain: the JSON-RPC client, the contracts' ABIs (embedded from contracts_abi/), EIP-1559 sending,
# the checkpoint publisher and the chain-event indexer. gateway → chain → registry, eip712.
set(HAN_CONTRACTS ProofRegistry VeHanVault MotionCreditManager EligibilityRegistry RewardVault)
set(HAN_CONTRACT_ABI_ENTRIES "")
foreach(contract ${HAN_CONTRACTS})
  set(abi_file ${CMAKE_SOURCE_DIR}/contracts_abi/${contract}.abi.json)
  file(READ ${abi_file} abi_json)
  string(APPEND HAN_CONTRACT_ABI_ENTRIES "    {\"${contract}\", R\"abi(${abi_json})abi\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${abi_file})
endforeach()
configure_file(contract_abis.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/contract_abis.h @ONLY)

file(GLOB HAN_CHAIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(han_chain ${HAN_CHAIN_SOURCES})
add_library(han::chain ALIAS han_chain)
target_include_directories(han_chain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(han_chain PUBLIC han::eip712 han::registry nlohmann_json::nlohmann_json
                                PRIVATE Boost::boost Threads::Threads)
han_compiles_asio(han_chain)

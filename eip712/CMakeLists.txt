# eip712: pure crypto and encoding (Keccak, secp256k1, typed data, ABI, RLP, keystore). No I/O.
file(GLOB HAN_EIP712_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(han_eip712 ${HAN_EIP712_SOURCES})
add_library(han::eip712 ALIAS han_eip712)
target_include_directories(han_eip712 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(han_eip712
  PUBLIC Boost::headers nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::SECP256K1 PkgConfig::CRYPTOPP OpenSSL::Crypto)

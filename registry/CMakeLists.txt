# registry: state (episodes, log, ledgers) in SQLite or PostgreSQL. Every write is one transaction.
file(GLOB HAN_REGISTRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(han_registry ${HAN_REGISTRY_SOURCES})
add_library(han::registry ALIAS han_registry)
target_include_directories(han_registry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(han_registry PUBLIC han::eip712 SQLite::SQLite3 Threads::Threads
                                   PRIVATE PkgConfig::PQXX OpenSSL::Crypto nlohmann_json::nlohmann_json)

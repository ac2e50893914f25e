# gateway: the episode pipeline (SPEC §2), configuration, keys and wiring (library han::gateway); the HTTP
# server in src/http/ (han::gateway_http); the chain client in chain/ (han::chain); the CLI `hanctl` (one file
# per subcommand group in hanctl/).
find_package(tomlplusplus REQUIRED)

# ---- chain (issue 8): han::chain, the JSON-RPC client, publisher and indexer (gateway/chain/) ----
add_subdirectory(chain)
# ---- end chain ----

file(GLOB HAN_GATEWAY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(han_gateway ${HAN_GATEWAY_SOURCES})
add_library(han::gateway ALIAS han_gateway)
target_include_directories(han_gateway PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# hnswlib (Debian libhnswlib-dev) is header-only under /usr/include/hnswlib.
target_link_libraries(han_gateway PUBLIC han::eip712 han::validator han::registry nlohmann_json::nlohmann_json
                                  PRIVATE han::chain tomlplusplus::tomlplusplus Threads::Threads)

file(GLOB HAN_HANCTL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hanctl/*.cpp)
add_executable(hanctl ${HAN_HANCTL_SOURCES})
target_include_directories(hanctl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/hanctl)
target_link_libraries(hanctl PRIVATE han::gateway han::eip712 han::validator han::validator_zoo han::validator_eval
                                     han::registry han::chain CLI11::CLI11
                                     spdlog::spdlog)

# --- HTTP server (han::gateway_http; g-http's block) ---
# Boost.Beast/Asio are header-only in Debian's libboost-dev; prometheus-cpp core only (we serve /metrics ourselves).
find_package(prometheus-cpp CONFIG REQUIRED)
file(GLOB HAN_HTTP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/http/*.cpp)
add_library(han_gateway_http ${HAN_HTTP_SOURCES})
add_library(han::gateway_http ALIAS han_gateway_http)
target_include_directories(han_gateway_http PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/http)
target_link_libraries(han_gateway_http PUBLIC han::gateway han::registry han::validator nlohmann_json::nlohmann_json
                                       PRIVATE prometheus-cpp::core spdlog::spdlog Boost::headers Threads::Threads)
han_compiles_asio(han_gateway_http)
target_link_libraries(hanctl PRIVATE han::gateway_http)
# --- end HTTP server ---

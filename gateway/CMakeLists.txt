# gateway: the episode pipeline (SPEC §2), configuration, keys and wiring (library han::gateway); the HTTP
# server in src/http/; the CLI `hanctl` (one file per subcommand group in hanctl/).
find_package(tomlplusplus REQUIRED)

file(GLOB HAN_GATEWAY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(han_gateway ${HAN_GATEWAY_SOURCES})
add_library(han::gateway ALIAS han_gateway)
target_include_directories(han_gateway PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# hnswlib (Debian libhnswlib-dev) is header-only under /usr/include/hnswlib.
target_link_libraries(han_gateway PUBLIC han::eip712 han::validator han::registry nlohmann_json::nlohmann_json
                                  PRIVATE tomlplusplus::tomlplusplus Threads::Threads)

file(GLOB HAN_HANCTL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hanctl/*.cpp)
add_executable(hanctl ${HAN_HANCTL_SOURCES})
target_include_directories(hanctl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/hanctl)
target_link_libraries(hanctl PRIVATE han::gateway han::eip712 han::validator han::registry CLI11::CLI11 spdlog::spdlog)

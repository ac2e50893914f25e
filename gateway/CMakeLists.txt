# ---- chain (issue 8): han::chain, the JSON-RPC client, publisher and indexer (gateway/chain/) ----
add_subdirectory(chain)
# ---- end chain ----

# gateway: HTTP, auth, configuration and wiring only; the CLI `hanctl` lives here too.
# Each subcommand group is one file in hanctl/ that defines its register_*_commands() function.
file(GLOB HAN_HANCTL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hanctl/*.cpp)
add_executable(hanctl ${HAN_HANCTL_SOURCES})
target_include_directories(hanctl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/hanctl)
target_link_libraries(hanctl PRIVATE han::eip712 han::validator han::registry han::chain CLI11::CLI11 spdlog::spdlog)
